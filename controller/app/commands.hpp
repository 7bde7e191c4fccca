#pragma once
// The commands of momentum-controller. Each adds itself to the app (options, --help text, example);
// its callback runs it and sets exit_code (momentum/common/command_line.hpp's codes).
#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "momentum/controller/closed_loop.hpp"
#include "momentum/controller_config.pb.h"

namespace momentum::controller::app {

// The options every command takes, as given on the command line.
struct CommonFlags {
  std::string config_path;  // default: configDir()/controller.pbtxt
  std::string plant = "sim";
  double realtime_factor = -1.0;         // < 0: the command's default
  int torque_limits = 0;                 // +1 --torque-limits, -1 --no-torque-limits, 0 the config's
  std::vector<double> noise;             // POS_STD,VEL_STD
  std::vector<std::string> pushes;       // START,DURATION,FX,FY,FZ[,LINK] each
  std::vector<std::string> mass_errors;  // LINK,ADDED_MASS[,X,Y,Z] each
  int domain = -1;                       // < 0: the config's
  std::string profile;                   // used when profile_given ("": Fast DDS's defaults, no profile)
  bool profile_given = false;
};

// The controller config with the flags applied.
struct CommonOptions {
  ControllerConfig config;
  double realtime_factor = 0.0;  // 0: as fast as possible
};

void addCommonOptions(CLI::App& command, CommonFlags& flags);
// A comma-separated flag value's items, and one of them as a finite number (else a UsageError
// naming `flag`, the item and the whole value).
std::vector<std::string> splitList(const std::string& text);
double listNumber(const std::string& text, const std::string& whole, const char* flag);
// Reads the config and applies the flags; default_realtime_factor when --realtime-factor is not given.
CommonOptions commonOptions(const CommonFlags& flags, double default_realtime_factor);
// The closed loop's rates, settle time, fall threshold and pacing from the options.
ClosedLoopOptions loopOptions(const CommonOptions& o);

void addRunCommand(CLI::App& app, int& exit_code);
void addServeCommand(CLI::App& app, int& exit_code);
void addDesignGainsCommand(CLI::App& app, int& exit_code);
void addBenchCommand(CLI::App& app, int& exit_code);
void addReplanCommand(CLI::App& app, int& exit_code);

}  // namespace momentum::controller::app
