// `momentum submit TASK_FILE` and `momentum status`: use a running momentumd over DDS.
#include <google/protobuf/struct.pb.h>
#include <unistd.h>

#include <atomic>
#include <csignal>
#include <cstdio>
#include <iostream>
#include <memory>
#include <stdexcept>
#include <thread>
#include <utility>

#include "commands.hpp"
#include "connection.hpp"
#include "momentum/client/client.hpp"
#include "momentum/common/command_line.hpp"
#include "momentum/common/text_proto.hpp"
#include "plan_summary.hpp"

namespace momentum::cli {

namespace {

std::atomic<bool> g_interrupted{false};

struct SubmitOptions {
  Connection c;
  std::string task_path, output;
  double cancel_after = 0.0;
  bool json = false;
};

int submit(const SubmitOptions& o) {
  const Connection& c = o.c;
  const std::string &task_path = o.task_path, &output = o.output;
  const double cancel_after = o.cancel_after;
  task::Task task;
  readMessage(task_path, &task);
  client::Client client(c.domain, c.profile, "", c.clientOptions());
  const auto timeout = std::chrono::milliseconds(static_cast<long>(c.timeout * 1e3));
  if (!client.waitForDaemon(timeout)) {
    std::cerr << "momentum: " << c.noDaemonMessage() << "\n";
    return kExitNoDaemon;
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
  // Ctrl-C or SIGTERM cancels the job on the daemon (which answers CANCELLED) instead of leaving it
  // to run out its budget there.
  struct sigaction action {};
  action.sa_handler = [](int) { g_interrupted = true; };
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
  const plan::Plan result = client.wait(submission, timeout, &g_interrupted);
  if (tty) std::fputc('\n', stderr);
  if (!output.empty()) writeMessage(output, result);
  std::cout << (o.json ? planSummaryJson(result) : planSummary(result)) << "\n";
  return result.statistics().status() == plan::OK ? kExitOk : kExitPlanNotOk;
}

struct StatusOptions {
  Connection c;
  bool json = false;
  StatusOptions() { c.timeout = 3.0; }
};

// One daemon's heartbeat as a JSON object (protobuf's Struct and its JSON printer).
google::protobuf::Value daemonJson(const client::DaemonInfo& d) {
  google::protobuf::Value v;
  auto& f = *v.mutable_struct_value()->mutable_fields();
  f["daemon_id"].set_string_value(d.daemon_id);
  f["version"].set_string_value(d.version);
  f["model_name"].set_string_value(d.model_name);
  f["model_hash"].set_string_value(d.model_hash);
  f["accepting"].set_bool_value(d.accepting);
  f["workers"].set_number_value(d.workers);
  f["workers_busy"].set_number_value(d.workers_busy);
  f["queue_depth"].set_number_value(d.queue_depth);
  f["queue_limit"].set_number_value(d.queue_limit);
  f["jobs_done"].set_number_value(static_cast<double>(d.jobs_done));
  f["jobs_failed"].set_number_value(static_cast<double>(d.jobs_failed));
  f["uptime"].set_number_value(d.uptime);
  return v;
}

// Daemons are discovered one by one, and on a loaded machine the last one can come seconds after
// the first (dds.shared_daemons once listed 2 of 3 after a fixed 1.2 s). So the list is taken once
// nothing new has been matched or heard for a heartbeat period and every matched daemon has been
// heard from, or after a longer quiet spell (a writer that never sends), or at the deadline.
void waitForDiscoveryToSettle(const client::Client& client, std::chrono::steady_clock::time_point deadline) {
  using Clock = std::chrono::steady_clock;
  constexpr auto kHeartbeatPeriod = std::chrono::milliseconds(1200);
  constexpr auto kLongestQuiet = std::chrono::seconds(3);
  std::pair<std::size_t, int> last{client.daemons().size(), client.daemonWritersMatched()};
  auto changed = Clock::now();
  while (Clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    const std::pair<std::size_t, int> now{client.daemons().size(), client.daemonWritersMatched()};
    if (now != last) {
      last = now;
      changed = Clock::now();
      continue;
    }
    const auto quiet = Clock::now() - changed;
    const bool all_heard = static_cast<int>(now.first) >= now.second;
    if ((quiet >= kHeartbeatPeriod && all_heard) || quiet >= kLongestQuiet) return;
  }
}

int status(const StatusOptions& o) {
  const Connection& c = o.c;
  client::Client client(c.domain, c.profile);
  const auto deadline =
      std::chrono::steady_clock::now() + std::chrono::milliseconds(static_cast<long>(c.timeout * 1e3));
  while (client.daemons().empty() && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  waitForDiscoveryToSettle(client, deadline);
  const auto daemons = client.daemons();
  if (o.json) {
    google::protobuf::Struct out;
    auto& f = *out.mutable_fields();
    f["domain"].set_number_value(c.domain);
    auto* list = f["daemons"].mutable_list_value();
    for (const auto& d : daemons) *list->add_values() = daemonJson(d);
    std::cout << toJson(out, {.one_line = true}) << "\n";
    return daemons.empty() ? kExitNoDaemon : kExitOk;
  }
  if (daemons.empty()) {
    std::cout << "no momentumd on domain " << c.domain << "\n";
    return kExitNoDaemon;
  }
  for (const auto& d : daemons) {
    std::cout << d.daemon_id << " v" << d.version << (d.accepting ? "" : " (stopping)") << ", model " << d.model_name
              << " (" << d.model_hash << "): workers " << d.workers_busy << "/" << d.workers << " busy, queue "
              << d.queue_depth << "/" << d.queue_limit << ", jobs done " << d.jobs_done << ", failed " << d.jobs_failed
              << ", up " << static_cast<long>(d.uptime) << " s\n";
  }
  return 0;
}

}  // namespace

void addSubmitCommand(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<SubmitOptions>();
  CLI::App* cmd = app.add_subcommand("submit", "send a task to a running momentumd over DDS and wait for its plan");
  cmd->add_option("TASK_FILE", o->task_path, "the task (.pbtxt protobuf text, .pb binary, .json)")->required();
  cmd->add_option("-o,--output", o->output, "write the plan here (.json, .pbtxt or .pb)");
  cmd->add_option("--cancel-after", o->cancel_after, "cancel the job if it has not finished after this many seconds")
      ->check(positive());
  cmd->add_flag("--json", o->json, "the summary as JSON");
  cmd->add_flag("--wait")->description("wait for the plan (the default; kept for scripts that say so)");
  addConnectionOptions(*cmd, o->c);
  setExamples(*cmd, {"momentum submit config/tasks/reach_single.pbtxt --domain 7 -o plan.json"});
  cmd->callback([o, &exit_code] { exit_code = submit(*o); });
}

void addStatusCommand(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<StatusOptions>();
  CLI::App* cmd = app.add_subcommand("status", "list the daemons on a domain and their load");
  cmd->add_flag("--json", o->json, "as JSON: {\"domain\": D, \"daemons\": [...]}");
  addConnectionOptions(*cmd, o->c, false);
  setExamples(*cmd, {"momentum status --domain 7", "momentum status --domain 7 --json"});
  cmd->callback([o, &exit_code] { exit_code = status(*o); });
}

}  // namespace momentum::cli
