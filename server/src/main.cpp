// momentumd: the Momentum planning daemon.
// usage: momentumd [--config config/momentumd.pbtxt] [--domain D] [--workers N] [--daemon-id ID]
#include <spdlog/spdlog.h>
#include <unistd.h>

#include <csignal>
#include <functional>
#include <iostream>
#include <thread>

#include "daemon.hpp"
#include "momentum/common/args.hpp"
#include "momentum/common/install_paths.hpp"
#include "momentum/common/text_proto.hpp"
#include "momentum/model/model_loader.hpp"

namespace {
std::atomic<bool> g_stop{false};
constexpr const char* kUsage =
    "usage: momentumd [--config FILE (config/momentumd.pbtxt)] [--domain D (0-232)] [--workers N (1-64)]\n"
    "                 [--daemon-id ID]\n";
}  // namespace

int main(int argc, char** argv) {
  // A stop request only sets a flag; the daemon's main loop does the orderly shutdown. (Blocking
  // the signals and sigwait-ing is not enough: libraries start threads before main.)
  struct sigaction action {};
  action.sa_handler = [](int) { g_stop = true; };
  sigemptyset(&action.sa_mask);
  sigaction(SIGTERM, &action, nullptr);
  sigaction(SIGINT, &action, nullptr);

  std::string config_path = momentum::configDir() + "/momentumd.pbtxt";
  std::vector<std::string> args(argv + 1, argv + argc);
  int domain = -1, workers = -1;
  std::string daemon_id;
  try {
    using momentum::cli::parseInteger;
    using momentum::cli::requireValue;
    for (size_t i = 0; i < args.size(); ++i) {
      const std::string& flag = args[i];
      if (flag == "--config") {
        config_path = requireValue(args, i, flag);
      } else if (flag == "--domain") {
        domain = parseInteger(requireValue(args, i, flag), flag, 0, 232);
      } else if (flag == "--workers") {
        workers = parseInteger(requireValue(args, i, flag), flag, 1, 64);
      } else if (flag == "--daemon-id") {
        daemon_id = requireValue(args, i, flag);
      } else if (flag == "--help" || flag == "-h") {
        std::cout << kUsage;
        return 0;
      } else if (flag == "--version") {
        std::cout << "momentumd " << MOMENTUM_VERSION << "\n";
        return 0;
      } else {
        throw momentum::cli::UsageError("unknown argument '" + flag + "'");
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
    options.robot_description = momentum::readFile(momentum::modelUrdfPath(model_path));
    momentum::server::Daemon daemon(model, options);
    daemon.run(g_stop);
    return 0;
  } catch (const momentum::cli::UsageError& e) {
    std::cerr << "momentumd: " << e.what() << "\n" << kUsage;
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "momentumd: " << e.what() << "\n";
    return 1;
  }
}
