// `momentum demo [--out DIR] [--daemon | --execute] [--domain D] [--profile XML] [--timeout S]`: the
// main job on the built-in default — plans the paper's three experiments on the CMU ballbot and
// prints their figures; plans go to DIR (default out/). With --daemon the plans come from a running
// momentumd through the client library (all three submitted at once); with --execute one at a time,
// each executed by a running momentum-controller, whose tracking figures are printed too.
// Otherwise an in-process planner makes them.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>

#include "commands.hpp"
#include "connection.hpp"
#include "experiments.hpp"
#include "momentum/client/client.hpp"
#include "momentum/client/tracking_listener.hpp"
#include "momentum/common/command_line.hpp"
#include "momentum/common/text_proto.hpp"
#include "momentum/model/model_loader.hpp"
#include "momentum/planner/planner.hpp"
#include "plan_summary.hpp"
#include "solve_progress_line.hpp"

namespace momentum::cli {

namespace {

std::vector<plan::Plan> planInProcess() {
  const Model model = loadModel(defaultModelConfigPath());
  std::cout << "CMU ballbot: " << model.nq() << " DOF, " << model.total_mass << " kg; planning in-process\n";
  Planner planner(model);
  std::vector<plan::Plan> plans;
  for (const auto& name : experimentNames()) plans.push_back(solveWithProgressLine(planner, loadExperiment(name)));
  return plans;
}

std::string trackingText(const momentum_msgs::msg::dds_::TrackingSummary_& s) {
  std::ostringstream out;
  out << std::fixed << std::setprecision(2) << "  executed: " << (s.fallen() ? "FALLEN" : "balanced") << ", max lean "
      << s.max_lean() * 180.0 / M_PI << " deg, ball (" << std::setprecision(3) << s.final_ball_x() << ", "
      << s.final_ball_y() << ") m";
  // From a topic: the three lists need not have the same length.
  const size_t n = std::min({s.final_errors().size(), s.rms_errors().size(), s.end_effector_names().size()});
  for (size_t i = 0; i < n; ++i) {
    out << std::setprecision(2) << ", " << s.end_effector_names()[i] << " tracking rms " << s.rms_errors()[i] * 100
        << " cm, final " << s.final_errors()[i] * 100 << " cm";
  }
  out << std::setprecision(3) << ", |h| " << s.final_linear_momentum() << " kg m/s after settling";
  return out.str();
}

// One experiment at a time: planned by the daemon, executed by the controller, then the next.
std::vector<plan::Plan> planAndExecute(const Connection& c) {
  client::Client client(c.domain, c.profile, "", c.clientOptions());
  client::TrackingListener tracking(c.domain, c.profile);
  const auto timeout = std::chrono::milliseconds(static_cast<long>(c.timeout * 1e3));
  if (!client.waitForDaemon(timeout)) throw NoDaemonError(c.noDaemonMessage());
  std::vector<plan::Plan> plans;
  for (const auto& name : experimentNames()) {
    auto submission = client.submit(loadExperiment(name));
    plans.push_back(client.wait(submission, timeout));
    std::cout << planSummary(plans.back()) << "\n";
    if (plans.back().statistics().status() != plan::OK) continue;
    const auto executed = tracking.next(timeout);
    std::cout << (executed ? trackingText(*executed) : "  executed: no tracking summary from momentum-controller")
              << "\n";
    if (!executed || executed->fallen()) plans.back().mutable_statistics()->set_status(plan::INTERNAL_ERROR);
  }
  return plans;
}

std::vector<plan::Plan> planThroughDaemon(const Connection& c) {
  client::Client client(c.domain, c.profile, "", c.clientOptions());
  const auto timeout = std::chrono::milliseconds(static_cast<long>(c.timeout * 1e3));
  if (!client.waitForDaemon(timeout)) throw NoDaemonError(c.noDaemonMessage());
  for (const auto& d : client.daemons()) {
    std::cout << "momentumd " << d.daemon_id << " v" << d.version << ": " << d.workers << " workers\n";
  }
  std::vector<client::Submission> submissions;
  for (const auto& name : experimentNames()) submissions.push_back(client.submit(loadExperiment(name)));
  std::vector<plan::Plan> plans;
  for (auto& s : submissions) plans.push_back(client.wait(s, timeout));
  return plans;
}

struct DemoOptions {
  std::string out_dir = "out";
  bool daemon = false, execute = false;
  Connection c;
};

int demo(const DemoOptions& o) {
  const std::string& out_dir = o.out_dir;
  const bool execute = o.execute;
  const bool daemon = o.daemon || o.execute;
  const Connection& c = o.c;
  std::filesystem::create_directories(out_dir);
  const std::vector<plan::Plan> plans = execute ? planAndExecute(c) : daemon ? planThroughDaemon(c) : planInProcess();
  int failures = 0;
  for (size_t i = 0; i < plans.size(); ++i) {
    const std::string path = out_dir + "/" + experimentNames()[i] + ".json";
    writeMessage(path, plans[i]);
    if (!execute) std::cout << planSummary(plans[i]) << "\n";
    std::cout << "  plan of " << experimentNames()[i] << ": " << path << "\n";
    if (plans[i].statistics().status() != plan::OK) ++failures;
  }
  return failures == 0 ? kExitOk : kExitPlanNotOk;
}

}  // namespace

void addDemoCommand(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<DemoOptions>();
  CLI::App* cmd = app.add_subcommand(
      "demo", "plan the paper's three experiments on the CMU ballbot, in-process or through momentumd");
  cmd->add_option("--out", o->out_dir, "where the plans go")->capture_default_str();
  auto* daemon = cmd->add_flag("--daemon", o->daemon, "plan through a running momentumd (all three at once)");
  cmd->add_flag("--execute", o->execute,
                "through momentumd, one at a time, each executed by a running momentum-controller")
      ->excludes(daemon);
  addConnectionOptions(*cmd, o->c);
  setExamples(*cmd, {"momentum demo --out out", "momentum demo --execute --domain 7"});
  cmd->callback([o, &exit_code] { exit_code = demo(*o); });
}

}  // namespace momentum::cli
