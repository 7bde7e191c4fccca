// `momentum plan TASK_FILE`: solves a task in-process, with a progress line on a terminal.
#include <iostream>
#include <memory>

#include "commands.hpp"
#include "momentum/common/command_line.hpp"
#include "momentum/common/text_proto.hpp"
#include "momentum/model/model_loader.hpp"
#include "momentum/planner/planner.hpp"
#include "plan_summary.hpp"
#include "solve_progress_line.hpp"

namespace momentum::cli {

namespace {

struct PlanOptions {
  std::string task_path, output, config_path = defaultModelConfigPath(), hessian;
  double time_budget = 0.0;
  bool json = false;
};

int runPlan(const PlanOptions& o) {
  const Model model = loadModel(o.config_path);
  task::Task task;
  readMessage(o.task_path, &task);
  if (o.time_budget > 0.0) task.mutable_solver()->set_time_budget(o.time_budget);
  if (o.hessian == "limited-memory") task.mutable_solver()->set_hessian(task::SolverOptions::LIMITED_MEMORY);
  if (o.hessian == "gauss-newton") task.mutable_solver()->set_hessian(task::SolverOptions::GAUSS_NEWTON);
  if (o.hessian == "exact") task.mutable_solver()->set_hessian(task::SolverOptions::EXACT);
  Planner planner(model);
  const plan::Plan result = solveWithProgressLine(planner, task);
  if (!o.output.empty()) writeMessage(o.output, result);
  std::cout << (o.json ? planSummaryJson(result) : planSummary(result)) << "\n";
  return result.statistics().status() == plan::OK ? kExitOk : kExitPlanNotOk;
}

}  // namespace

void addPlanCommand(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<PlanOptions>();
  CLI::App* cmd = app.add_subcommand("plan", "solve a task in-process and print a one-line summary");
  cmd->add_option("TASK_FILE", o->task_path, "the task (.pbtxt protobuf text, .pb binary, .json)")->required();
  cmd->add_option("-o,--output", o->output, "write the plan here (.json, .pbtxt or .pb)");
  cmd->add_option("--model", o->config_path, "the robot's model config")->capture_default_str();
  cmd->add_option("--time-budget", o->time_budget, "CPU seconds for the solve (default: the task's)")
      ->check(positive());
  cmd->add_option("--hessian", o->hessian, "overrides the task's Hessian")
      ->check(CLI::IsMember({"exact", "gauss-newton", "limited-memory"}));
  cmd->add_flag("--json", o->json, "the summary as JSON");
  setExamples(*cmd, {"momentum plan config/tasks/reach_single.pbtxt -o plan.json",
                     "momentum plan config/tasks/base_goal.pbtxt --json --time-budget 30"});
  cmd->callback([o, &exit_code] { exit_code = runPlan(*o); });
}

}  // namespace momentum::cli
