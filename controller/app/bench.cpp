// `momentum-controller bench [--runs N] [options]`: plans each of the paper's experiments, then
// executes them on the simulator as fast as it goes, timing every controller tick. Prints the
// tick's median and p99, and the real-time factor of simulator + controller (plant time / wall time).
#include <algorithm>
#include <chrono>
#include <iomanip>
#include <iostream>
#include <memory>

#include "commands.hpp"
#include "dart_plant.hpp"
#include "momentum/common/command_line.hpp"
#include "momentum/common/install_paths.hpp"
#include "momentum/common/quantile.hpp"
#include "momentum/common/text_proto.hpp"
#include "momentum/controller/closed_loop.hpp"
#include "momentum/model/model_loader.hpp"
#include "momentum/planner/planner.hpp"

namespace momentum::controller::app {

namespace {
struct BenchOptions {
  CommonFlags flags;
  int runs = 3;
};

int bench(const BenchOptions& options) {
  const CommonOptions o = commonOptions(options.flags, 0.0);
  const int runs = options.runs;
  const Model model = loadModel(o.config.model());
  Planner planner(model);
  std::vector<double> tick_us, factors;
  for (const char* name : {"reach_single", "reach_double", "base_goal"}) {
    task::Task task;
    readMessage(configDir() + "/tasks/" + name + ".pbtxt", &task);
    const plan::Plan plan = planner.plan(task);
    const PlanReference reference(plan, model.nq(), model.nu());
    for (int r = 0; r < runs; ++r) {
      DartPlant plant(model, modelUrdfPath(o.config.model()), o.config.simulation());
      TrackingController controller(model, o.config);
      TrackingMonitor monitor(model, endEffectorLinks(model));
      ClosedLoop loop(plant, controller, monitor, loopOptions(o));
      loop.schedule(std::shared_ptr<const PlanReference>(&reference, [](const PlanReference*) {}), 0.0);
      const auto wall = std::chrono::steady_clock::now();
      while (loop.tick() && (loop.tracking() || loop.pending())) tick_us.push_back(loop.lastComputeSeconds() * 1e6);
      const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall).count();
      factors.push_back(plant.time() / seconds);
    }
  }
  std::cout << std::fixed << std::setprecision(1) << "controller tick: median " << quantile(tick_us, 0.5) << " us, p99 "
            << quantile(tick_us, 0.99) << " us, max " << quantile(tick_us, 1.0) << " us over " << tick_us.size()
            << " ticks at " << o.config.rate() << " Hz\n"
            << "simulator + controller: " << quantile(factors, 0.5) << "x real time (median of " << factors.size()
            << " runs, DART step " << o.config.simulation().step() * 1e3 << " ms)\n";
  return cli::kExitOk;
}

}  // namespace

void addBenchCommand(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<BenchOptions>();
  CLI::App* cmd = app.add_subcommand(
      "bench",
      "plan the three experiments, execute each on the simulator as fast as it goes: tick time, real-time "
      "factor");
  cmd->add_option("--runs", o->runs, "executions per experiment")
      ->check(cli::wholeNumber(1, 1000))
      ->capture_default_str();
  addCommonOptions(*cmd, o->flags);
  cli::setExamples(*cmd, {"momentum-controller bench --runs 3"});
  cmd->callback([o, &exit_code] { exit_code = bench(*o); });
}

}  // namespace momentum::controller::app
