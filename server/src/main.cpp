// momentumd: the Momentum planning daemon.
// usage: momentumd [--config config/momentumd.pbtxt] [--domain D] [--workers N] [--daemon-id ID]
#include <spdlog/spdlog.h>
#include <unistd.h>

#include <csignal>
#include <functional>
#include <iostream>
#include <thread>

#include "daemon.hpp"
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

  std::string config_path = std::string(MOMENTUM_CONFIG_DIR) + "/momentumd.pbtxt";
  std::vector<std::string> args(argv + 1, argv + argc);
  int domain = -1, workers = -1;
  std::string daemon_id;
  try {
    for (size_t i = 0; i < args.size(); ++i) {
      auto value = [&]() -> std::string {
        if (i + 1 >= args.size()) throw std::invalid_argument(args[i] + " needs a value");
        return args[++i];
      };
      if (args[i] == "--config") {
        config_path = value();
      } else if (args[i] == "--domain") {
        domain = std::stoi(value());
      } else if (args[i] == "--workers") {
        workers = std::stoi(value());
      } else if (args[i] == "--daemon-id") {
        daemon_id = value();
      } else {
        throw std::invalid_argument("unknown argument '" + args[i] + "'");
      }
    }
    std::string model_path;
    momentum::server::DaemonOptions options = momentum::server::readDaemonConfig(config_path, &model_path);
    if (domain >= 0) options.domain = domain;
    if (workers > 0) options.workers = workers;
    if (!daemon_id.empty()) options.daemon_id = daemon_id;
    if (options.daemon_id.empty()) options.daemon_id = "momentumd-" + std::to_string(getpid());
    const momentum::Model model = momentum::loadModel(model_path);
    options.model_hash = std::to_string(std::hash<std::string>{}(momentum::readFile(model_path)));
    momentum::server::Daemon daemon(model, options);
    daemon.run(g_stop);
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "momentumd: " << e.what() << "\n";
    return 1;
  }
}
