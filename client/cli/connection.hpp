#pragma once
// The options every command that talks to momentumd takes: --domain, --profile, --timeout, and
// the robot model the daemon must serve (--model, --any-model).
#include <CLI/CLI.hpp>
#include <chrono>
#include <string>

#include "momentum/client/client.hpp"
#include "momentum/common/command_line.hpp"
#include "momentum/common/install_paths.hpp"
#include "momentum/model/model_loader.hpp"

namespace momentum::cli {

struct Connection {
  int domain = 0;
  std::string profile = configDir() + "/fastdds/shm.xml";
  double timeout = 60.0;  // s
  std::string model = defaultModelConfigPath();
  bool any_model = false;

  std::chrono::milliseconds timeoutMs() const { return std::chrono::milliseconds(static_cast<long>(timeout * 1e3)); }
  // The client library's options: only daemons serving this model (unless --any-model).
  client::ClientOptions clientOptions() const {
    client::ClientOptions o;
    if (!any_model) o.model_hash = modelIdentity(model).hash;
    return o;
  }
  // What "no daemon" means with these options.
  std::string noDaemonMessage() const {
    return "no momentumd answered on domain " + std::to_string(domain) +
           (any_model ? std::string() : " serving the model of " + model + " (any model: --any-model)");
  }
};

// with_model: the command sends jobs (status and the loop's steering do not).
inline void addConnectionOptions(CLI::App& command, Connection& c, bool with_model = true) {
  command.add_option("--domain", c.domain, "DDS domain of the daemons")
      ->check(wholeNumber(0, 232))
      ->capture_default_str();
  command.add_option("--profile", c.profile, "Fast DDS profile (XML)")->capture_default_str();
  command.add_option("--timeout", c.timeout, "seconds to wait for a daemon and for each answer")
      ->check(positive())
      ->capture_default_str();
  if (!with_model) return;
  command
      .add_option("--model", c.model,
                  "the robot model's config: only a daemon serving this model (the same config and URDF) plans "
                  "the jobs")
      ->check(CLI::ExistingFile)
      ->capture_default_str();
  command.add_flag("--any-model", c.any_model, "any daemon plans the jobs, whatever model it serves");
}

}  // namespace momentum::cli
