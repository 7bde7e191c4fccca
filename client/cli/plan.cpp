// `momentum plan TASK_FILE [-o plan.json|.pbtxt|.pb] [--model CONFIG] [--time-budget S]`: solves in-process.
#include <cstdio>
#include <iostream>

#include "commands.hpp"
#include "momentum/common/args.hpp"
#include "momentum/common/text_proto.hpp"
#include "momentum/model/model_loader.hpp"
#include "momentum/planner/planner.hpp"
#include "plan_summary.hpp"

namespace momentum::cli {

int plan(const std::vector<std::string>& args) {
  std::string config_path = defaultModelConfigPath(), task_path, output;
  std::string hessian;
  double time_budget = 0.0;
  for (size_t i = 0; i < args.size(); ++i) {
    if (args[i] == "--model") {
      config_path = requireValue(args, i, "--model");
    } else if (args[i] == "-o" || args[i] == "--output") {
      output = requireValue(args, i, args[i]);
    } else if (args[i] == "--hessian") {
      hessian = requireValue(args, i, "--hessian");
      if (hessian != "gauss-newton" && hessian != "limited-memory" && hessian != "exact") {
        throw UsageError("--hessian must be exact, gauss-newton or limited-memory");
      }
    } else if (args[i] == "--time-budget") {
      time_budget = parseNumber(requireValue(args, i, "--time-budget"), "--time-budget");
      if (time_budget <= 0.0) throw UsageError("--time-budget must be > 0 s");
    } else if (!args[i].empty() && args[i][0] == '-') {
      throw UsageError("plan: unknown option '" + args[i] + "'");
    } else if (task_path.empty()) {
      task_path = args[i];
    } else {
      throw UsageError("plan: more than one task file");
    }
  }
  if (task_path.empty()) throw UsageError("plan: no task file");
  const Model model = loadModel(config_path);
  task::Task task;
  readMessage(task_path, &task);
  if (time_budget > 0.0) task.mutable_solver()->set_time_budget(time_budget);
  if (hessian == "limited-memory") task.mutable_solver()->set_hessian(task::SolverOptions::LIMITED_MEMORY);
  if (hessian == "gauss-newton") task.mutable_solver()->set_hessian(task::SolverOptions::GAUSS_NEWTON);
  if (hessian == "exact") task.mutable_solver()->set_hessian(task::SolverOptions::EXACT);
  Planner planner(model);
  const plan::Plan result = planner.plan(task);
  if (!output.empty()) writeMessage(output, result);
  std::cout << planSummary(result) << "\n";
  return result.statistics().status() == plan::OK ? 0 : 3;
}

}  // namespace momentum::cli
