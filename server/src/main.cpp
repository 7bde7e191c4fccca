// momentumd: the Momentum planning daemon.
#include <spdlog/spdlog.h>
#include <unistd.h>

#include <csignal>
#include <functional>
#include <iostream>
#include <thread>

#include "daemon.hpp"
#include "momentum/common/command_line.hpp"
#include "momentum/common/install_paths.hpp"
#include "momentum/common/text_proto.hpp"
#include "momentum/model/model_loader.hpp"

namespace {
std::atomic<bool> g_stop{false};
}  // namespace

int main(int argc, char** argv) {
  // A stop request only sets a flag; the daemon's main loop does the orderly shutdown. (Blocking
  // the signals and sigwait-ing is not enough: libraries start threads before main.)
  struct sigaction action {};
  action.sa_handler = [](int) { g_stop = true; };
  sigemptyset(&action.sa_mask);
  sigaction(SIGTERM, &action, nullptr);
  sigaction(SIGINT, &action, nullptr);

  CLI::App app(
      "momentumd: the Momentum planning daemon. Keeps the model and warm-started planners in memory, "
      "takes tasks over DDS and publishes their plans; SIGTERM or SIGINT stops it in order.",
      "momentumd");
  momentum::cli::configureRoot(app);
  std::string config_path = momentum::configDir() + "/momentumd.pbtxt";
  int domain = -1, workers = -1;
  std::string daemon_id;
  app.add_option("--config", config_path, "the daemon's config (protobuf text)")->capture_default_str();
  app.add_option("--domain", domain, "DDS domain, overrides the config's")->check(momentum::cli::wholeNumber(0, 232));
  app.add_option("--workers", workers, "planning threads, overrides the config's")
      ->check(momentum::cli::wholeNumber(1, 64));
  app.add_option("--daemon-id", daemon_id, "the id clients see (default momentumd-PID-HOSTNAME)");
  momentum::cli::setExamples(app, {"momentumd --domain 7 --workers 2"});
  int exit_code = 0;
  app.callback([&] {
    std::string model_path;
    momentum::server::DaemonOptions options = momentum::server::readDaemonConfig(config_path, &model_path);
    if (domain >= 0) options.domain = domain;
    if (workers > 0) options.workers = workers;
    if (!daemon_id.empty()) options.daemon_id = daemon_id;
    if (options.daemon_id.empty()) {
      // With the host name: every container's daemon is PID 1, and two replicas of one pod must
      // not share an id (the younger would stop as a duplicate).
      char host[256] = {};
      const bool named = gethostname(host, sizeof(host) - 1) == 0 && host[0] != '\0';
      options.daemon_id =
          "momentumd-" + std::to_string(getpid()) + (named ? "-" + std::string(host).substr(0, 64) : "");
    }
    const momentum::Model model = momentum::loadModel(model_path);
    const momentum::ModelIdentity identity = momentum::modelIdentity(model_path);
    options.model_hash = identity.hash;
    options.model_name = identity.name;
    options.robot_description = momentum::readFile(momentum::modelUrdfPath(model_path));
    momentum::server::Daemon daemon(model, options);
    daemon.run(g_stop);
    if (const std::string why = daemon.duplicateOf(); !why.empty()) {
      spdlog::error("momentumd {} stopped: {}", options.daemon_id, why);
      exit_code = 1;
    }
  });
  return momentum::cli::run(app, argc, argv, exit_code);
}
