#pragma once
// The subcommands of momentum-controller; each returns the process exit code.
#include <string>
#include <vector>

#include "momentum/controller/closed_loop.hpp"
#include "momentum/controller_config.pb.h"

namespace momentum::controller::app {

struct CommonOptions {
  ControllerConfig config;
  double realtime_factor = 0.0;  // 0: as fast as possible
};

// Parses --config, --plant, --realtime-factor, --torque-limits, --noise, --push, --domain, --profile
// at args[i]; false if args[i] is none of them.
bool commonOption(const std::vector<std::string>& args, size_t& i, CommonOptions& o);
CommonOptions defaultOptions(const std::vector<std::string>& args);
// The closed loop's rates, settle time, fall threshold and pacing from the options.
ClosedLoopOptions loopOptions(const CommonOptions& o);

int run(const std::vector<std::string>& args);
int serve(const std::vector<std::string>& args);
int designGains(const std::vector<std::string>& args);
int bench(const std::vector<std::string>& args);

}  // namespace momentum::controller::app
