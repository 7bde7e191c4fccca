// momentum-controller: the 500 Hz tracking controller with its simulated plant (DART).
#include "commands.hpp"
#include "momentum/common/command_line.hpp"
#include "momentum/common/memory_policy.hpp"

int main(int argc, char** argv) {
  momentum::keepFreedMemoryForNextSolves();  // replan solves in-process (lock-step)
  CLI::App app(
      "momentum-controller: the 500 Hz tracking controller (PD-PID balance cascade, arm impedance) with "
      "its simulated plant (DART).",
      "momentum-controller");
  momentum::cli::configureRoot(app);
  app.require_subcommand(1);
  int exit_code = 0;
  momentum::controller::app::addRunCommand(app, exit_code);
  momentum::controller::app::addServeCommand(app, exit_code);
  momentum::controller::app::addDesignGainsCommand(app, exit_code);
  momentum::controller::app::addBenchCommand(app, exit_code);
  momentum::controller::app::addReplanCommand(app, exit_code);
  return momentum::cli::run(app, argc, argv, exit_code);
}
