#pragma once
// Where the re-planning loop's plans are solved: a Planner in this process (on its own thread), or
// momentumd through the client library (in its own process: transport and queueing are part of
// the delay). One solve is in flight at a time; the loop polls for it between control ticks.
#include <chrono>
#include <memory>
#include <optional>
#include <string>

#include "momentum/model/model.hpp"
#include "momentum/plan.pb.h"
#include "momentum/task.pb.h"

namespace momentum::controller::app {

class ReplanPlanner {
 public:
  virtual ~ReplanPlanner() = default;
  // Starts solving `task` (the previous solve has been polled or abandoned).
  virtual void start(const task::Task& task) = 0;
  // The plan, once solved, waiting up to `wait` for it; std::nullopt while it is still solving.
  virtual std::optional<plan::Plan> poll(std::chrono::milliseconds wait) = 0;
  // Gives up the solve in flight: it is cancelled, and its answer dropped if it still comes.
  virtual void abandon() = 0;
  // Where the plans come from, for the summary ("in-process", "momentumd <id>").
  virtual std::string name() const = 0;
};

// Solves in this process, each on a thread of its own (warm starts kept between them).
std::unique_ptr<ReplanPlanner> inProcessPlanner(const Model& model);

// Sends each solve to momentumd on `domain` (`profile`: Fast DDS's, "" for its defaults). Throws
// std::runtime_error when no daemon answers within `wait_for_daemon`.
// model_hash: only a daemon serving the controller's model (momentum::modelIdentity) plans.
std::unique_ptr<ReplanPlanner> daemonPlanner(int domain, const std::string& profile, const std::string& model_hash,
                                             std::chrono::milliseconds wait_for_daemon);

// The answer of the solve in flight, waiting for as long as it takes (a daemon that dies answers
// TIMEOUT through the client library's own checks); and a solve started and waited for.
plan::Plan awaitAnswer(ReplanPlanner& planner);
plan::Plan solveNow(ReplanPlanner& planner, const task::Task& task);

}  // namespace momentum::controller::app
