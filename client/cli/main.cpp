// `momentum`: the command-line tool of the Momentum planner.
#include <iostream>
#include <string>
#include <vector>

#include "commands.hpp"
#include "momentum/common/args.hpp"

namespace {

constexpr const char* kUsage =
    "usage: momentum <command> [options]\n"
    "commands:\n"
    "  model inspect [--model CONFIG] [--q 19 numbers] [--qd 19 numbers] [--json]\n"
    "      the model at a state: joints, mass, COM, centroidal momentum, end-effector poses, limits\n"
    "  plan TASK_FILE [-o PLAN(.json|.pbtxt|.pb)] [--model CONFIG] [--time-budget CPU_S]\n"
    "       [--hessian exact|gauss-newton|limited-memory]\n"
    "      solve a task in-process and print a one-line summary\n"
    "  demo [--out DIR] [--daemon | --execute] [--domain D] [--profile XML] [--timeout S]\n"
    "      plan the paper's three experiments on the CMU ballbot, in-process or through momentumd\n"
    "      (--execute: and have momentum-controller execute each on the simulated robot)\n"
    "  bench [--runs N] [--threads 1|2] [--hessian exact|gauss-newton|limited-memory] [--ignore-limits]\n"
    "      cold and warm solve medians of the three experiments\n"
    "  submit TASK_FILE [--domain D] [--profile XML] [--timeout S] [--cancel-after S] [-o PLAN]\n"
    "      send a task to a running momentumd over DDS and wait for its plan\n"
    "  status [--domain D] [--profile XML]   list the daemons and their load\n"
    "  load [--clients K] [--jobs M] [--seed S] [--max-offset M] [--domain D] [--profile XML] [--timeout S]\n"
    "       [--ignore-limits] [--allow-collision]\n"
    "      K concurrent clients x M jobs against the daemons: throughput, latency, statuses, lost\n"
    "  bench-daemon [--runs N] [--jobs M] [--domain D] [--profile XML]\n"
    "      the daemon's overhead over an in-process solve, and warm re-plan throughput\n"
    "  report PLAN [--tracking LOG] [--model CONFIG] [-o plan.html]\n"
    "      one self-contained HTML file: the plan's plots and a 3D replay (with the executed motion)\n"
    "  --version\n"
    "exit codes: 0 done (plan OK), 1 error, 2 usage error, 3 plan not OK, 4 no answer from a daemon\n";

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty()) {
    std::cerr << kUsage;
    return 2;
  }
  if (args[0] == "--version") {
    std::cout << "momentum " << MOMENTUM_VERSION << "\n";
    return 0;
  }
  // `momentum --help` and `momentum COMMAND ... --help`: the usage of every command.
  for (const auto& a : args) {
    if (a == "--help" || a == "-h") {
      std::cout << kUsage;
      return 0;
    }
  }
  try {
    if (args.size() >= 2 && args[0] == "model" && args[1] == "inspect") {
      return momentum::cli::modelInspect({args.begin() + 2, args.end()});
    }
    if (args[0] == "plan") return momentum::cli::plan({args.begin() + 1, args.end()});
    if (args[0] == "demo") return momentum::cli::demo({args.begin() + 1, args.end()});
    if (args[0] == "bench") return momentum::cli::bench({args.begin() + 1, args.end()});
    if (args[0] == "submit") return momentum::cli::submit({args.begin() + 1, args.end()});
    if (args[0] == "status") return momentum::cli::status({args.begin() + 1, args.end()});
    if (args[0] == "load") return momentum::cli::load({args.begin() + 1, args.end()});
    if (args[0] == "report") return momentum::cli::report({args.begin() + 1, args.end()});
    if (args[0] == "bench-daemon") return momentum::cli::benchDaemon({args.begin() + 1, args.end()});
    std::cerr << "momentum: unknown command '" << args[0] << "'\n" << kUsage;
    return 2;
  } catch (const momentum::cli::UsageError& e) {
    std::cerr << "momentum: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "momentum: " << e.what() << "\n";
    return 1;
  }
}
