// `momentum-controller run PLAN_FILE [--log FILE]`: the plan executed on the simulated robot from its
// first knot's state, then balancing for the settle time; prints the tracking figures and writes
// what was executed (for `momentum report --tracking`).
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>

#include "commands.hpp"
#include "dart_plant.hpp"
#include "momentum/common/command_line.hpp"
#include "momentum/common/text_proto.hpp"
#include "momentum/controller/closed_loop.hpp"
#include "momentum/model/model_loader.hpp"
#include "momentum/tracking_log.pb.h"
#include "summary_text.hpp"
#include "tracking_log_record.hpp"

namespace momentum::controller::app {

namespace {

struct RunOptions {
  CommonFlags flags;
  std::string plan_path, log_path;
};

int run(const RunOptions& options) {
  const CommonOptions o = commonOptions(options.flags, 0.0);
  const std::string &plan_path = options.plan_path, &log_path = options.log_path;
  plan::Plan plan;
  readMessage(plan_path, &plan);
  const Model model = loadModel(o.config.model());
  const PlanReference reference(plan, model.nq(), model.nu());
  DartPlant plant(model, modelUrdfPath(o.config.model()), o.config.simulation());
  VectorX q0(model.nq()), qd0(model.nq()), u0(model.nu());
  reference.sample(0.0, q0, qd0, u0);
  plant.reset(q0, qd0);
  TrackingController controller(model, o.config);
  controller.hold(q0);
  TrackingMonitor monitor(model, endEffectorLinks(model));
  ClosedLoopOptions loop = loopOptions(o);
  TrackingLog log;
  log.set_task_name(plan.task_name());
  for (const auto& name : model.jointNames()) log.add_joint_names(name);
  if (!log_path.empty()) {
    loop.on_sample = [&log](const TrackingSample& sample, const Plant& p, const VectorX&, bool) {
      appendSample(log, sample.t, sample, p);
    };
  }
  const TrackingSummary s = executePlan(plant, controller, monitor, reference, loop);
  std::cout << summaryText(plan.task_name(), s) << "\n";
  if (!log_path.empty()) writeMessage(log_path, log);
  return s.fallen ? cli::kExitPlanNotOk : cli::kExitOk;
}

}  // namespace

void addRunCommand(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<RunOptions>();
  CLI::App* cmd = app.add_subcommand("run",
                                     "execute one plan on the simulated robot and print the tracking figures "
                                     "(exit 3 if the robot falls)");
  cmd->add_option("PLAN_FILE", o->plan_path, "the plan (.json, .pbtxt or .pb)")->required();
  cmd->add_option("--log", o->log_path, "write what was executed here (for momentum report --tracking)");
  addCommonOptions(*cmd, o->flags);
  cli::setExamples(*cmd, {"momentum-controller run out/base_goal.json --log out/base_goal.tracking.json",
                          "momentum-controller run out/reach_single.json --push 1.0,0.2,150,0,0"});
  cmd->callback([o, &exit_code] { exit_code = run(*o); });
}

}  // namespace momentum::controller::app
