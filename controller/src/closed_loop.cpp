#include "momentum/controller/closed_loop.hpp"

#include <chrono>
#include <cmath>
#include <thread>

namespace momentum::controller {

std::vector<std::string> endEffectorLinks(const Model& model) {
  std::vector<std::string> links;
  for (const auto& e : model.end_effectors) links.push_back(model.frames[static_cast<size_t>(e.frame)].name);
  return links;
}

TrackingSummary executePlan(Plant& plant, TrackingController& controller, TrackingMonitor& monitor,
                            const PlanReference& plan, const ClosedLoopOptions& options) {
  const double period = 1.0 / options.rate;
  const double start = plant.time();
  const double end = start + plan.duration() + options.settle_time;
  controller.follow(&plan, start);
  monitor.startPlan();
  VectorX u = VectorX::Zero(plant.q().size() - 2);
  const auto wall_start = std::chrono::steady_clock::now();
  double next_sample = start;
  bool fallen = false;
  while (plant.time() < end - 1e-9) {
    const double t = plant.time();
    controller.compute(t, plant.q(), plant.qd(), u);
    if (t >= next_sample - 1e-9) {
      const TrackingSample& sample = monitor.observe(plant, controller.referencePosition(), t - start);
      monitor.accumulate(sample, t - start <= plan.duration());
      if (options.on_sample) options.on_sample(sample, plant);
      next_sample += options.report_period;
      if (sample.lean > options.fall_lean) {
        fallen = true;
        break;
      }
    }
    plant.apply(u, period);
    if (options.realtime_factor > 0.0) {
      const auto due = wall_start + std::chrono::duration<double>((plant.time() - start) / options.realtime_factor);
      std::this_thread::sleep_until(due);
    }
  }
  monitor.accumulate(monitor.observe(plant, controller.referencePosition(), plant.time() - start), false);
  TrackingSummary s = monitor.summary(plan.endEffectorNames());
  s.fallen = fallen;
  controller.hold(plan.finalPose());
  return s;
}

}  // namespace momentum::controller
