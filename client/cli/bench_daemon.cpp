// `momentum bench-daemon [--runs N] [--jobs M] [--domain D] [--profile XML]`: what momentumd adds
// over an in-process solve, against a running daemon. Overhead = request published → result
// received, minus the daemon's solve and queue time, over N warm re-plans of reach_single (40 knots,
// the goal moved ±1 cm each time); then the throughput of M warm re-plans, two per worker in flight,
// from S independent streams (S clients' re-plan sequences, each its own goal family: one robot's
// re-plans form a chain, each warm from the one before, so only separate streams can use workers
// in parallel without starting from each other's plans).
#include <algorithm>
#include <deque>
#include <iomanip>
#include <iostream>
#include <memory>
#include <string>

#include "commands.hpp"
#include "connection.hpp"
#include "experiments.hpp"
#include "momentum/client/client.hpp"
#include "momentum/common/command_line.hpp"

namespace momentum::cli {

namespace {

struct BenchDaemonOptions {
  Connection c;
  int runs = 20, jobs = 20, streams = 1;
  std::string linear_solver = "supernodal";
};

// Stream s's task: the base task, in a goal family of its own (task name) after the first.
task::Task streamTask(const task::Task& base, int stream) {
  task::Task task = base;
  if (stream > 0) task.set_name(base.name() + "_stream" + std::to_string(stream));
  return task;
}

int benchDaemon(const BenchDaemonOptions& o) {
  const Connection& c = o.c;
  const int runs = o.runs, jobs = o.jobs;
  client::Client client(c.domain, c.profile, "", c.clientOptions());
  const auto timeout = std::chrono::milliseconds(static_cast<long>(c.timeout * 1e3));
  if (!client.waitForDaemon(timeout)) {
    std::cerr << "momentum: " << c.noDaemonMessage() << "\n";
    return kExitNoDaemon;
  }
  task::Task base = loadExperiment("reach_single");
  base.mutable_solver()->set_warm_start(true);
  base.mutable_solver()->set_linear_solver(o.linear_solver == "mumps" ? task::SolverOptions::MUMPS
                                                                      : task::SolverOptions::SUPERNODAL);
  {
    // Warm every worker up for every stream (the first solve of a horizon or family is cold).
    std::vector<client::Submission> first;
    for (const auto& d : client.daemons()) {
      for (unsigned w = 0; w < d.workers; ++w) {
        for (int stream = 0; stream < o.streams; ++stream) first.push_back(client.submit(streamTask(base, stream)));
      }
    }
    for (auto& s : first) client.wait(s, timeout);
  }
  std::vector<double> overhead, solve, round_trip;
  int failed = 0;
  for (int r = 0; r < runs; ++r) {
    task::Task task = base;
    shiftGoals(task, r % 2 == 0 ? 0.01 : -0.01, 0.0, 0.0);
    const auto start = std::chrono::steady_clock::now();
    auto submission = client.submit(task);
    const plan::Plan plan = client.wait(submission, timeout);
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    if (plan.statistics().status() != plan::OK) {
      ++failed;
      continue;
    }
    const double inside = (plan.statistics().wall_time() + plan.statistics().queue_time()) * 1e3;
    round_trip.push_back(ms);
    solve.push_back(plan.statistics().wall_time() * 1e3);
    overhead.push_back(ms - inside);
  }
  std::cout << std::fixed << std::setprecision(2);
  std::cout << "warm re-plans: " << round_trip.size() << " (" << failed << " not OK)\n";
  std::cout << "round_trip_ms median " << quantile(round_trip, 0.5) << ", solve_ms median " << quantile(solve, 0.5)
            << "\n";
  std::cout << "overhead_ms median " << quantile(overhead, 0.5) << ", p95 " << quantile(overhead, 0.95) << "\n";

  // Throughput: M jobs kept 2 per worker in flight (running and next in the queue), below the queue limit,
  // taken in turn from the streams; stream s is its own family (task name), so a daemon's planner keeps
  // it warm (planner.hpp) and its workers prefer their own family's jobs (job_board.hpp). Within a
  // stream the goal steps 2 mm a job, 10 steps and back.
  unsigned workers = 0;
  for (const auto& d : client.daemons()) workers += d.workers;
  const size_t window = std::max(2u, 2 * workers);
  std::deque<client::Submission> in_flight;
  int ok = 0, submitted = 0;
  const auto start = std::chrono::steady_clock::now();
  while (submitted < jobs || !in_flight.empty()) {
    if (submitted < jobs && in_flight.size() < window) {
      const int step = submitted / o.streams;
      task::Task task = streamTask(base, submitted % o.streams);
      shiftGoals(task, 0.002 * (step % 10), 0.0, 0.0);
      in_flight.push_back(client.submit(task));
      ++submitted;
      continue;
    }
    ok += client.wait(in_flight.front(), timeout).statistics().status() == plan::OK ? 1 : 0;
    in_flight.pop_front();
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::cout << "throughput: " << jobs << " warm re-plans from " << o.streams << " stream(s), " << window
            << " in flight, " << ok << " OK, " << ok / seconds << " plans/s\n";
  return failed == 0 && ok == jobs ? kExitOk : kExitPlanNotOk;
}

}  // namespace

void addBenchDaemonCommand(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<BenchDaemonOptions>();
  CLI::App* cmd = app.add_subcommand(
      "bench-daemon", "the daemon's overhead over an in-process solve, and warm re-plan throughput (needs momentumd)");
  cmd->add_option("--runs", o->runs, "warm re-plans timed one at a time")
      ->check(wholeNumber(1, 100000))
      ->capture_default_str();
  cmd->add_option("--jobs", o->jobs, "warm re-plans for the throughput, two per worker in flight")
      ->check(wholeNumber(1, 100000))
      ->capture_default_str();
  cmd->add_option("--streams", o->streams,
                  "independent re-plan streams (goal families) the throughput's jobs come from in turn")
      ->check(wholeNumber(1, 16))
      ->capture_default_str();
  cmd->add_option("--linear-solver", o->linear_solver, "the KKT solver of the jobs (MUMPS: one solve at a time)")
      ->check(CLI::IsMember({"supernodal", "mumps"}))
      ->capture_default_str();
  addConnectionOptions(*cmd, o->c);
  setExamples(*cmd, {"momentum bench-daemon --domain 7", "momentum bench-daemon --domain 7 --streams 2",
                     "momentum bench-daemon --domain 7 --linear-solver mumps"});
  cmd->callback([o, &exit_code] { exit_code = benchDaemon(*o); });
}

}  // namespace momentum::cli
