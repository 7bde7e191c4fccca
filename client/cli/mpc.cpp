// `momentum mpc TASK_FILE [replan options]`: the task executed while momentumd re-plans it online,
// with a live status line: `momentum-controller replan TASK_FILE --daemon --wall-clock --live` and
// the options given. The loop lives in the controller, which owns the robot (README, re-planning);
// this command runs it from the planner's CLI.
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <memory>
#include <vector>

#include "commands.hpp"
#include "momentum/common/command_line.hpp"

namespace momentum::cli {

namespace {

// momentum-controller next to this binary (installed), in the build tree's controller/, or on PATH.
std::string controllerBinary() {
  std::error_code error;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", error);
  if (!error) {
    for (const auto& candidate : {self.parent_path() / "momentum-controller",
                                  self.parent_path().parent_path() / "controller" / "momentum-controller"}) {
      if (access(candidate.c_str(), X_OK) == 0) return candidate.string();
    }
  }
  return "momentum-controller";  // execvp looks it up on PATH
}

}  // namespace

void addMpcCommand(CLI::App& app, int& exit_code) {
  auto task_path = std::make_shared<std::string>();
  CLI::App* cmd = app.add_subcommand(
      "mpc",
      "execute a task on the robot while momentumd re-plans it online (momentum-controller replan --daemon "
      "--wall-clock --live; any of replan's options follow the task, see momentum-controller replan --help)");
  cmd->add_option("TASK_FILE", *task_path, "the task (.pbtxt, .json or .pb)")->required();
  cmd->allow_extras();
  setExamples(*cmd, {"momentum mpc config/tasks/reach_single.pbtxt --domain 7 --rate 10 --loop-id arm1"});
  cmd->callback([cmd, task_path, &exit_code] {
    const std::string binary = controllerBinary();
    std::vector<std::string> args = {binary, "replan", *task_path, "--daemon", "--wall-clock", "--live"};
    for (const auto& extra : cmd->remaining()) args.push_back(extra);
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    std::cout.flush();
    execvp(binary.c_str(), argv.data());
    std::cerr << "momentum mpc: cannot run " << binary << ": " << std::strerror(errno) << "\n";
    exit_code = kExitError;
  });
}

}  // namespace momentum::cli
