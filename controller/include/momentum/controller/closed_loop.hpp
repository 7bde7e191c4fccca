#pragma once
// Runs the controller against a plant at the control rate: executes a plan from the plant's current
// time, then balances at its last pose for the settle time, and summarizes the run.
#include <functional>

#include "momentum/controller/plant.hpp"
#include "momentum/controller/tracking_controller.hpp"
#include "momentum/controller/tracking_monitor.hpp"

namespace momentum::controller {

struct ClosedLoopOptions {
  double rate = 500.0;           // Hz
  double settle_time = 2.0;      // s after the plan's last knot
  double fall_lean = 0.5;        // rad: beyond this the run stops as fallen
  double realtime_factor = 0.0;  // 0: as fast as possible; 1: paced at real time
  double report_period = 0.02;   // s between monitor samples (50 Hz)
  // Called at every monitor sample (for publishing joint states and tracking reports).
  std::function<void(const TrackingSample&, const Plant&)> on_sample;
};

TrackingSummary executePlan(Plant& plant, TrackingController& controller, TrackingMonitor& monitor,
                            const PlanReference& plan, const ClosedLoopOptions& options);

// The end-effector links of the model, in its end-effector order.
std::vector<std::string> endEffectorLinks(const Model& model);

}  // namespace momentum::controller
