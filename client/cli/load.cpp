// `momentum load [--clients K] [--jobs M] [--seed S] [--max-offset M] [--domain D] [--profile XML]
// [--timeout S] [--ignore-limits] [--allow-collision] [--burst]`: K concurrent clients, each with its own DDS
// participant, submit M jobs one after another (the paper's experiments in turn, goals moved by a random offset), or
// with --burst all M at once (a flood: most are answered BUSY); prints throughput, latency percentiles, counts per
// status and lost requests (no reply within the timeout).
#include <atomic>
#include <iomanip>
#include <iostream>
#include <map>
#include <memory>
#include <mutex>
#include <random>
#include <thread>

#include "commands.hpp"
#include "connection.hpp"
#include "experiments.hpp"
#include "momentum/client/client.hpp"
#include "momentum/common/command_line.hpp"

namespace momentum::cli {

namespace {

struct LoadOptions {
  Connection c;
  int clients = 8, jobs = 100;
  unsigned seed = 1;
  double max_offset = 0.05;
  bool ignore_limits = false;    // the tasks with actuator_limits: IGNORE_LIMITS (cheaper solves)
  bool allow_collision = false;  // and self_collision: ALLOW_COLLISION
  bool burst = false;            // each client sends all its jobs at once, then waits for them
  LoadOptions() { c.timeout = 120.0; }
};

int load(const LoadOptions& o) {
  const Connection& c = o.c;
  const int clients = o.clients, jobs = o.jobs;
  const unsigned seed = o.seed;
  const double max_offset = o.max_offset;
  const bool ignore_limits = o.ignore_limits, allow_collision = o.allow_collision;
  std::vector<task::Task> experiments;
  for (const auto& name : experimentNames()) {
    experiments.push_back(loadExperiment(name));
    if (ignore_limits) experiments.back().set_actuator_limits(task::Task::IGNORE_LIMITS);
    if (allow_collision) experiments.back().set_self_collision(task::Task::ALLOW_COLLISION);
  }
  const auto timeout = std::chrono::milliseconds(static_cast<long>(c.timeout * 1e3));

  std::mutex mutex;
  std::vector<double> latencies_ms;
  std::map<std::string, int> statuses;
  std::map<std::string, int> daemons;
  int lost = 0, mismatched = 0, no_daemon = 0;
  std::atomic<int> ready{0};
  std::atomic<bool> go{false};
  std::vector<std::thread> threads;
  for (int k = 0; k < clients; ++k) {
    threads.emplace_back([&, k] {
      client::Client client(c.domain, c.profile, "", c.clientOptions());
      const bool found = client.waitForDaemon(std::chrono::seconds(30));
      ++ready;
      while (!go.load()) std::this_thread::sleep_for(std::chrono::milliseconds(5));
      if (!found) {
        std::lock_guard<std::mutex> lock(mutex);
        ++no_daemon;
        return;
      }
      std::mt19937 rng(seed * 7919u + static_cast<unsigned>(k));
      std::uniform_real_distribution<double> offset(-max_offset, max_offset);
      int made = 0;
      auto next = [&] {
        task::Task task = experiments[static_cast<size_t>((k + made++) % 3)];
        shiftGoals(task, offset(rng), offset(rng), offset(rng));
        task.mutable_solver()->set_warm_start(true);
        return task;
      };
      // Sent one after another, or (--burst) all before the first answer is awaited.
      std::vector<client::Submission> sent;
      std::vector<std::chrono::steady_clock::time_point> sent_at;
      for (int j = 0; o.burst && j < jobs; ++j) {
        sent_at.push_back(std::chrono::steady_clock::now());
        sent.push_back(client.submit(next()));
      }
      for (int j = 0; j < jobs; ++j) {
        if (!o.burst) {
          sent_at.push_back(std::chrono::steady_clock::now());
          sent.push_back(client.submit(next()));
        }
        auto& submission = sent[static_cast<size_t>(j)];
        const plan::Plan plan = client.wait(submission, timeout);
        const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() -
                                                                    sent_at[static_cast<size_t>(j)])
                              .count();
        const bool answered = !plan.request_id().empty();
        std::lock_guard<std::mutex> lock(mutex);
        if (!answered) {
          ++lost;
          continue;
        }
        if (plan.request_id() != submission.request_id) ++mismatched;
        latencies_ms.push_back(ms);
        ++statuses[plan::Status_Name(plan.statistics().status())];
        ++daemons[plan.daemon_id()];
      }
    });
  }
  while (ready.load() < clients) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  const auto start = std::chrono::steady_clock::now();
  go = true;
  for (auto& t : threads) t.join();
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  const int answered = static_cast<int>(latencies_ms.size());
  std::cout << std::fixed << std::setprecision(1);
  std::cout << "load: " << clients << " clients x " << jobs << " jobs in " << seconds << " s\n";
  std::cout << "throughput: " << std::setprecision(2) << answered / seconds << " plans/s\n" << std::setprecision(1);
  std::cout << "latency_ms: p50 " << quantile(latencies_ms, 0.5) << ", p95 " << quantile(latencies_ms, 0.95) << ", p99 "
            << quantile(latencies_ms, 0.99) << "\n";
  std::cout << "statuses:";
  for (const auto& [name, n] : statuses) std::cout << " " << name << "=" << n;
  std::cout << "\ndaemons:";
  for (const auto& [name, n] : daemons) std::cout << " " << name << "=" << n;
  std::cout << "\nanswered: " << answered << "\nlost: " << lost << "\nmismatched: " << mismatched << "\n";
  if (no_daemon > 0) std::cout << "clients that found no daemon: " << no_daemon << "\n";
  return lost == 0 && mismatched == 0 && no_daemon == 0 ? kExitOk : kExitPlanNotOk;
}

}  // namespace

void addLoadCommand(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<LoadOptions>();
  CLI::App* cmd = app.add_subcommand(
      "load", "K concurrent clients x M jobs against the daemons: throughput, latency, statuses, lost");
  cmd->add_option("--clients", o->clients, "concurrent clients, each its own DDS participant")
      ->check(wholeNumber(1, 64))
      ->capture_default_str();
  cmd->add_option("--jobs", o->jobs, "jobs per client, one after another")
      ->check(wholeNumber(1, 1000000))
      ->capture_default_str();
  cmd->add_option("--seed", o->seed, "seed of the goal offsets")
      ->check(wholeNumber(0, 2147483647))
      ->capture_default_str();
  cmd->add_option("--max-offset", o->max_offset, "largest random goal offset, m")
      ->check(numberIn(0.0, 0.3))
      ->capture_default_str();
  cmd->add_flag("--ignore-limits", o->ignore_limits, "plan without the actuator limits (cheaper solves)");
  cmd->add_flag("--allow-collision", o->allow_collision, "plan without the self-collision rows");
  cmd->add_flag("--burst", o->burst, "each client sends all its jobs at once (a flood), then waits for each");
  addConnectionOptions(*cmd, o->c);
  setExamples(*cmd, {"momentum load --clients 4 --jobs 25 --domain 7"});
  cmd->callback([o, &exit_code] { exit_code = load(*o); });
}

}  // namespace momentum::cli
