// `momentum demo [--out DIR]`: the main job on the built-in default — plans the paper's three
// experiments on the CMU ballbot and prints their figures; plans go to DIR (default out/).
#include <filesystem>
#include <iostream>

#include "args.hpp"
#include "commands.hpp"
#include "momentum/common/text_proto.hpp"
#include "momentum/model/model_loader.hpp"
#include "momentum/planner/planner.hpp"
#include "plan_summary.hpp"

namespace momentum::cli {

int demo(const std::vector<std::string>& args) {
  std::string out_dir = "out";
  for (size_t i = 0; i < args.size(); ++i) {
    if (args[i] == "--out") {
      out_dir = requireValue(args, i, "--out");
    } else {
      throw UsageError("demo: unknown argument '" + args[i] + "'");
    }
  }
  std::filesystem::create_directories(out_dir);
  const Model model = loadModel(defaultModelConfigPath());
  std::cout << "CMU ballbot: " << model.nq() << " DOF, " << model.total_mass << " kg\n";
  Planner planner(model);
  int failures = 0;
  for (const char* name : {"reach_single", "reach_double", "base_goal"}) {
    task::Task task;
    readMessage(std::string(MOMENTUM_CONFIG_DIR) + "/tasks/" + name + ".pbtxt", &task);
    const plan::Plan plan = planner.plan(task);
    const std::string path = out_dir + "/" + name + ".json";
    writeMessage(path, plan);
    std::cout << planSummary(plan) << "\n  plan: " << path << "\n";
    if (plan.statistics().status() != plan::OK) ++failures;
  }
  return failures == 0 ? 0 : 3;
}

}  // namespace momentum::cli
