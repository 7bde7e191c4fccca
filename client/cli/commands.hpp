#pragma once
// The commands of `momentum`. Each adds itself to the app (its options, --help text and example);
// its callback runs the command and sets exit_code (momentum/common/command_line.hpp's codes).
#include <CLI/CLI.hpp>

namespace momentum::cli {

void addModelCommand(CLI::App& app, int& exit_code);        // model inspect
void addPlanCommand(CLI::App& app, int& exit_code);         // plan
void addDemoCommand(CLI::App& app, int& exit_code);         // demo
void addBenchCommand(CLI::App& app, int& exit_code);        // bench
void addSubmitCommand(CLI::App& app, int& exit_code);       // submit
void addStatusCommand(CLI::App& app, int& exit_code);       // status
void addLoadCommand(CLI::App& app, int& exit_code);         // load
void addBenchDaemonCommand(CLI::App& app, int& exit_code);  // bench-daemon
void addReportCommand(CLI::App& app, int& exit_code);
void addLoopCommands(CLI::App& app, int& exit_code);  // loop-goal, loop-cancel
void addMpcCommand(CLI::App& app, int& exit_code);    // mpc

}  // namespace momentum::cli
