// `momentum`: the command-line tool of the Momentum planner.
#include "commands.hpp"
#include "momentum/common/command_line.hpp"
#include "momentum/common/memory_policy.hpp"

int main(int argc, char** argv) {
  momentum::keepFreedMemoryForNextSolves();  // plan, demo and bench solve in-process
  CLI::App app(
      "momentum: plans whole-body motions for the CMU ballbot in-process, or sends them to momentumd "
      "over DDS; inspects the model; benchmarks; renders plan reports.",
      "momentum");
  momentum::cli::configureRoot(app);
  app.require_subcommand(1);
  int exit_code = 0;
  momentum::cli::addModelCommand(app, exit_code);
  momentum::cli::addPlanCommand(app, exit_code);
  momentum::cli::addDemoCommand(app, exit_code);
  momentum::cli::addBenchCommand(app, exit_code);
  momentum::cli::addSubmitCommand(app, exit_code);
  momentum::cli::addStatusCommand(app, exit_code);
  momentum::cli::addLoadCommand(app, exit_code);
  momentum::cli::addBenchDaemonCommand(app, exit_code);
  momentum::cli::addReportCommand(app, exit_code);
  momentum::cli::addLoopCommands(app, exit_code);
  momentum::cli::addMpcCommand(app, exit_code);
  return momentum::cli::run(app, argc, argv, exit_code);
}
