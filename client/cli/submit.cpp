// `momentum submit TASK_FILE [--domain D] [--profile XML] [--timeout S] [--cancel-after S] [-o PLAN]` and
// `momentum status [--domain D] [--profile XML]`: use a running momentumd over DDS.
#include <unistd.h>

#include <cstdio>
#include <iostream>
#include <thread>

#include "commands.hpp"
#include "connection.hpp"
#include "momentum/client/client.hpp"
#include "momentum/common/args.hpp"
#include "momentum/common/text_proto.hpp"
#include "plan_summary.hpp"

namespace momentum::cli {

int submit(const std::vector<std::string>& args) {
  Connection c;
  std::string task_path, output;
  double cancel_after = 0.0;
  for (size_t i = 0; i < args.size(); ++i) {
    if (connectionOption(args, i, c)) continue;
    if (args[i] == "--cancel-after") {
      cancel_after = parseNumber(requireValue(args, i, "--cancel-after"), "--cancel-after");
      if (cancel_after <= 0.0) throw UsageError("--cancel-after must be > 0 s");
    } else if (args[i] == "-o" || args[i] == "--output") {
      output = requireValue(args, i, args[i]);
    } else if (args[i] == "--wait") {
      // Waiting is the default; kept for scripts that say so.
    } else if (!args[i].empty() && args[i][0] == '-') {
      throw UsageError("submit: unknown option '" + args[i] + "'");
    } else if (task_path.empty()) {
      task_path = args[i];
    } else {
      throw UsageError("submit: more than one task file");
    }
  }
  if (task_path.empty()) throw UsageError("submit: no task file");
  task::Task task;
  readMessage(task_path, &task);
  client::Client client(c.domain, c.profile);
  const auto timeout = std::chrono::milliseconds(static_cast<long>(c.timeout * 1e3));
  if (!client.waitForDaemon(timeout)) {
    std::cerr << "momentum: no momentumd answered on domain " << c.domain << "\n";
    return 4;
  }
  // The live progress line: rewritten in place on a terminal, one line per change of state otherwise.
  const bool tty = isatty(STDERR_FILENO) != 0;
  auto last_state = std::make_shared<int>(0);
  auto submission = client.submit(task, [tty, last_state](const client::JobProgress& p) {
    const int state = static_cast<int>(p.state);
    if (!tty && state == *last_state) return;
    *last_state = state;
    std::fprintf(stderr, "%s%s on %s: iteration %d, objective %.4g, infeasibility %.2g, %.1f s%s", tty ? "\r" : "",
                 p.state == client::JobProgress::State::kRunning ? "running" : "queued", p.daemon_id.c_str(),
                 p.iteration, p.objective, p.infeasibility, p.elapsed, tty ? "   " : "\n");
  });
  if (cancel_after > 0.0 && submission.plan.wait_for(std::chrono::milliseconds(
                                static_cast<long>(cancel_after * 1e3))) != std::future_status::ready) {
    // Not done in time: cancel it; the daemon answers CANCELLED (or with the plan if it finished first).
    client.cancel(submission.request_id);
  }
  const plan::Plan result = client.wait(submission, timeout);
  if (tty) std::fputc('\n', stderr);
  if (!output.empty()) writeMessage(output, result);
  std::cout << planSummary(result) << "\n";
  return result.statistics().status() == plan::OK ? 0 : 3;
}

int status(const std::vector<std::string>& args) {
  Connection c;
  c.timeout = 3.0;
  for (size_t i = 0; i < args.size(); ++i) {
    if (!connectionOption(args, i, c)) throw UsageError("status: unknown argument '" + args[i] + "'");
  }
  client::Client client(c.domain, c.profile);
  const auto deadline =
      std::chrono::steady_clock::now() + std::chrono::milliseconds(static_cast<long>(c.timeout * 1e3));
  while (client.daemons().empty() && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(1200));  // one heartbeat period, to hear them all
  const auto daemons = client.daemons();
  if (daemons.empty()) {
    std::cout << "no momentumd on domain " << c.domain << "\n";
    return 4;
  }
  for (const auto& d : daemons) {
    std::cout << d.daemon_id << " v" << d.version << (d.accepting ? "" : " (stopping)") << ": workers "
              << d.workers_busy << "/" << d.workers << " busy, queue " << d.queue_depth << "/" << d.queue_limit
              << ", jobs done " << d.jobs_done << ", failed " << d.jobs_failed << ", up " << static_cast<long>(d.uptime)
              << " s\n";
  }
  return 0;
}

}  // namespace momentum::cli
