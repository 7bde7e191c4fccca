// `momentum loop-goal LOOP_ID TASK_FILE` and `momentum loop-cancel LOOP_ID`: steer a running
// re-planning loop (momentum-controller replan --loop-id LOOP_ID) from another process, over DDS.
#include <iostream>
#include <memory>

#include "commands.hpp"
#include "connection.hpp"
#include "momentum/client/loop_steering.hpp"
#include "momentum/common/command_line.hpp"
#include "momentum/common/text_proto.hpp"
#include "momentum/transport/request_checks.hpp"

namespace momentum::cli {

namespace {

struct LoopOptions {
  Connection c{.timeout = 10.0};
  std::string loop_id, task_path;
};

int steer(const LoopOptions& o, bool cancel) {
  if (const std::string problem = transport::idProblem(o.loop_id, "LOOP_ID"); !problem.empty()) {
    throw UsageError(problem);
  }
  task::Task goals;
  if (!cancel) readMessage(o.task_path, &goals);
  client::LoopSteering steering(o.c.domain, o.c.profile);
  if (!steering.waitForLoop(o.c.timeoutMs())) {
    std::cerr << "momentum: no re-planning loop listens on domain " << o.c.domain << "\n";
    return kExitNoDaemon;
  }
  const bool delivered =
      cancel ? steering.cancel(o.loop_id, o.c.timeoutMs()) : steering.setGoals(o.loop_id, goals, o.c.timeoutMs());
  if (!delivered) {
    std::cerr << "momentum: the re-planning loops on domain " << o.c.domain << " did not acknowledge within "
              << o.c.timeout << " s\n";
    return kExitError;
  }
  std::cout << (cancel ? "cancel" : "goals") << " delivered to the re-planning loops on domain " << o.c.domain
            << " for loop " << o.loop_id << " (a loop of another id ignores it; the loop says what it did)\n";
  return kExitOk;
}

}  // namespace

void addLoopCommands(CLI::App& app, int& exit_code) {
  auto goal = std::make_shared<LoopOptions>();
  CLI::App* cmd = app.add_subcommand(
      "loop-goal", "give a running re-planning loop (momentum-controller replan --loop-id) new goals: the task's");
  cmd->add_option("LOOP_ID", goal->loop_id, "the loop's id")->required();
  cmd->add_option("TASK_FILE", goal->task_path, "a task whose end_effectors and base goals become the loop's")
      ->required();
  addConnectionOptions(*cmd, goal->c, false);
  setExamples(*cmd, {"momentum loop-goal arm1 config/tasks/reach_single.pbtxt --domain 7"});
  cmd->callback([goal, &exit_code] { exit_code = steer(*goal, false); });

  auto cancel = std::make_shared<LoopOptions>();
  CLI::App* c = app.add_subcommand(
      "loop-cancel", "cancel a running re-planning loop's goal: the robot balances in place where it stands");
  c->add_option("LOOP_ID", cancel->loop_id, "the loop's id")->required();
  addConnectionOptions(*c, cancel->c, false);
  setExamples(*c, {"momentum loop-cancel arm1 --domain 7"});
  c->callback([cancel, &exit_code] { exit_code = steer(*cancel, true); });
}

}  // namespace momentum::cli
