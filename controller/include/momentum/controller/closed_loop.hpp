#pragma once
// The one closed loop of controller and plant at the control rate, used by `momentum-controller
// run`, `serve` and `bench` and by the tests: it switches to a new plan at its start time, samples the run for the
// monitor at the report rate, ends a plan after its settle time (or when the robot falls, or when
// a newer plan preempts it) with a summary, and can pace plant time to the wall clock.
#include <chrono>
#include <functional>
#include <memory>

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
  // At every monitor sample (for logs, joint states and tracking reports): the sample, the plant,
  // the inputs of the tick, and whether a plan is being tracked (or settled).
  std::function<void(const TrackingSample&, const Plant&, const VectorX& u, bool tracking)> on_sample;
  // When a plan ends: settled, fallen (summary.fallen), or preempted by a newer plan.
  std::function<void(const TrackingSummary&, bool preempted)> on_plan_end;
  // Just before a plan starts (simulation only: e.g. put the robot at the plan's first knot). The
  // loop's clocks restart from the plant's time afterwards.
  std::function<void(const PlanReference&)> on_plan_start;
};

class ClosedLoop {
 public:
  ClosedLoop(Plant& plant, TrackingController& controller, TrackingMonitor& monitor, ClosedLoopOptions options);

  // `plan` starts at plant time `start` (at once if it has passed). A plan scheduled before the
  // previous one started replaces it.
  void schedule(std::shared_ptr<const PlanReference> plan, double start);
  // A re-plan from the robot's own (predicted) state: its t = 0 is plant time `stamp`, and it takes
  // over at the first tick at or after the stamp without blending from the last reference (it
  // already starts where the robot is). A stamp already past is the caller's to drop. A pending
  // re-plan whose stamp has come starts before this one is scheduled.
  void scheduleReplan(std::shared_ptr<const PlanReference> plan, double stamp);
  // Stops following plans (the running one ends as preempted, a pending one is dropped) and balances
  // in place where the robot stands: a re-planning loop left without a valid plan for too long.
  void holdInPlace();
  // One control period: switch plans if one is due, compute the inputs, step the plant, sample and
  // end the plan when due. False once the robot has fallen.
  bool tick();

  bool tracking() const { return active_ != nullptr; }  // a plan is running or settling
  bool pending() const { return pending_ != nullptr; }
  int plansStarted() const { return plans_; }
  const TrackingSummary& lastSummary() const { return last_summary_; }
  // Wall time of the last tick's controller computation (for `momentum-controller bench`).
  double lastComputeSeconds() const { return compute_seconds_; }

 private:
  void start(double t);
  void endPlan(bool preempted, bool final_sample);
  void anchorPacing();

  Plant& plant_;
  TrackingController& controller_;
  TrackingMonitor& monitor_;
  ClosedLoopOptions options_;
  std::shared_ptr<const PlanReference> active_, pending_;
  double pending_start_ = 0.0, plan_start_ = 0.0, next_sample_ = 0.0;
  bool pending_replan_ = false;
  std::chrono::steady_clock::time_point pace_wall_;
  double pace_plant_ = 0.0;
  VectorX u_;
  TrackingSummary last_summary_;
  double compute_seconds_ = 0.0;
  bool fallen_ = false;
  int plans_ = 0;
};

// Executes one plan from the plant's current time, then balances at its last pose for the settle
// time (or until the robot falls), and summarizes the run.
TrackingSummary executePlan(Plant& plant, TrackingController& controller, TrackingMonitor& monitor,
                            const PlanReference& plan, const ClosedLoopOptions& options);

// The end-effector links of the model, in its end-effector order.
std::vector<std::string> endEffectorLinks(const Model& model);

}  // namespace momentum::controller
