#pragma once
// The options every command that talks to momentumd takes: --domain, --profile, --timeout.
#include <string>
#include <vector>

#include "momentum/common/args.hpp"
#include "momentum/common/install_paths.hpp"

namespace momentum::cli {

struct Connection {
  int domain = 0;
  std::string profile = configDir() + "/fastdds/shm.xml";
  double timeout = 60.0;  // s
};

// Consumes args[i] (and its value) when it is a connection option.
inline bool connectionOption(const std::vector<std::string>& args, size_t& i, Connection& c) {
  if (args[i] == "--domain") {
    c.domain = static_cast<int>(parseNumber(requireValue(args, i, "--domain"), "--domain"));
    if (c.domain < 0 || c.domain > 232) throw UsageError("--domain must be in [0, 232]");
    return true;
  }
  if (args[i] == "--profile") {
    c.profile = requireValue(args, i, "--profile");
    return true;
  }
  if (args[i] == "--timeout") {
    c.timeout = parseNumber(requireValue(args, i, "--timeout"), "--timeout");
    if (c.timeout <= 0.0) throw UsageError("--timeout must be > 0 s");
    return true;
  }
  return false;
}

}  // namespace momentum::cli
