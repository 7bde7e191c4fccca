#pragma once
// The options every command that talks to momentumd takes: --domain, --profile, --timeout.
#include <CLI/CLI.hpp>
#include <chrono>
#include <string>

#include "momentum/common/command_line.hpp"
#include "momentum/common/install_paths.hpp"

namespace momentum::cli {

struct Connection {
  int domain = 0;
  std::string profile = configDir() + "/fastdds/shm.xml";
  double timeout = 60.0;  // s

  std::chrono::milliseconds timeoutMs() const { return std::chrono::milliseconds(static_cast<long>(timeout * 1e3)); }
};

inline void addConnectionOptions(CLI::App& command, Connection& c) {
  command.add_option("--domain", c.domain, "DDS domain of the daemons")
      ->check(wholeNumber(0, 232))
      ->capture_default_str();
  command.add_option("--profile", c.profile, "Fast DDS profile (XML)")->capture_default_str();
  command.add_option("--timeout", c.timeout, "seconds to wait for a daemon and for each answer")
      ->check(positive())
      ->capture_default_str();
}

}  // namespace momentum::cli
