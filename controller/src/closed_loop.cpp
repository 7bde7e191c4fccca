#include "momentum/controller/closed_loop.hpp"

#include <chrono>
#include <cmath>
#include <thread>

namespace momentum::controller {
namespace {
constexpr double kTimeEpsilon = 1e-9;  // s: plant times are sums of periods
}  // namespace

std::vector<std::string> endEffectorLinks(const Model& model) {
  std::vector<std::string> links;
  for (const auto& e : model.end_effectors) links.push_back(model.frames[static_cast<size_t>(e.frame)].name);
  return links;
}

ClosedLoop::ClosedLoop(Plant& plant, TrackingController& controller, TrackingMonitor& monitor,
                       ClosedLoopOptions options)
    : plant_(plant),
      controller_(controller),
      monitor_(monitor),
      options_(std::move(options)),
      next_sample_(plant.time()),
      u_(VectorX::Zero(plant.q().size() - 2)) {
  anchorPacing();
}

void ClosedLoop::anchorPacing() {
  pace_wall_ = std::chrono::steady_clock::now();
  pace_plant_ = plant_.time();
}

void ClosedLoop::schedule(std::shared_ptr<const PlanReference> plan, double start) {
  pending_ = std::move(plan);
  pending_start_ = start;
  pending_replan_ = false;
}

void ClosedLoop::scheduleReplan(std::shared_ptr<const PlanReference> plan, double stamp) {
  // A pending plan whose stamp has come takes over first: the newer one follows it, not replaces it.
  if (pending_ && plant_.time() >= pending_start_ - kTimeEpsilon) start(plant_.time());
  pending_ = std::move(plan);
  pending_start_ = stamp;
  pending_replan_ = true;
}

void ClosedLoop::start(double t) {
  if (active_) endPlan(true, false);
  active_ = std::move(pending_);
  if (!pending_replan_ && options_.on_plan_start) {
    options_.on_plan_start(*active_);
    t = plant_.time();
    next_sample_ = t;
    anchorPacing();
  }
  // A re-plan's clock is its stamp's, whatever tick it begins on.
  plan_start_ = pending_replan_ ? pending_start_ : t;
  controller_.follow(active_.get(), plan_start_,
                     pending_replan_ ? TrackingController::Switch::kJump : TrackingController::Switch::kBlend);
  monitor_.startPlan();
  ++plans_;
}

void ClosedLoop::endPlan(bool preempted, bool final_sample) {
  if (final_sample) {
    monitor_.accumulate(monitor_.observe(plant_, controller_.referencePosition(), plant_.time() - plan_start_), false);
  }
  last_summary_ = monitor_.summary(active_->endEffectorNames());
  last_summary_.fallen = fallen_;
  if (options_.on_plan_end) options_.on_plan_end(last_summary_, preempted);
  if (!preempted) {
    controller_.hold(active_->finalPose());
    active_.reset();
  }
}

void ClosedLoop::holdInPlace() {
  pending_.reset();
  if (active_) {
    endPlan(/*preempted=*/true, /*final_sample=*/true);
    active_.reset();
  }
  controller_.hold(plant_.q());
}

bool ClosedLoop::tick() {
  if (fallen_) return false;
  const double period = 1.0 / options_.rate;
  double t = plant_.time();
  if (pending_ && t >= pending_start_ - kTimeEpsilon) {
    start(t);
    t = plant_.time();
  }
  const auto compute_start = std::chrono::steady_clock::now();
  controller_.compute(t, plant_.q(), plant_.qd(), u_);
  compute_seconds_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - compute_start).count();
  if (t >= next_sample_ - kTimeEpsilon) {
    const double since = active_ ? t - plan_start_ : 0.0;
    const TrackingSample& sample = monitor_.observe(plant_, controller_.referencePosition(), since);
    if (active_) monitor_.accumulate(sample, since <= active_->duration());
    if (options_.on_sample) options_.on_sample(sample, plant_, u_, active_ != nullptr);
    next_sample_ += options_.report_period;
    if (sample.lean > options_.fall_lean) {
      fallen_ = true;
      if (active_) endPlan(false, true);
      return false;
    }
  }
  plant_.apply(u_, period);
  if (options_.realtime_factor > 0.0) {
    std::this_thread::sleep_until(
        pace_wall_ + std::chrono::duration<double>((plant_.time() - pace_plant_) / options_.realtime_factor));
  }
  if (active_ && plant_.time() >= plan_start_ + active_->duration() + options_.settle_time - kTimeEpsilon) {
    endPlan(false, true);
  }
  return true;
}

TrackingSummary executePlan(Plant& plant, TrackingController& controller, TrackingMonitor& monitor,
                            const PlanReference& plan, const ClosedLoopOptions& options) {
  ClosedLoop loop(plant, controller, monitor, options);
  // The caller owns the plan: a shared pointer that does not delete it.
  loop.schedule(std::shared_ptr<const PlanReference>(&plan, [](const PlanReference*) {}), plant.time());
  while (loop.tick() && (loop.tracking() || loop.pending())) {
  }
  return loop.lastSummary();
}

}  // namespace momentum::controller
