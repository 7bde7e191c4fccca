#pragma once
// Receding-horizon re-planning on the simulated robot. Every period the task is re-planned from the
// robot's measured state, advanced to the plan's stamp (one period on) as the executing plan moves;
// the plan takes over at its stamp, or is dropped as stale if it comes later. The horizon keeps its
// length (the task's N intervals from each stamp), and each solve starts warm from the previous
// solution advanced along time. Two clocks:
// - lock-step: simulated time waits while the planner solves, and a plan counts as late when its
//   solve time (measured, or a fixed one for deterministic runs) exceeds the period;
// - wall clock: the plant runs at real time while the planner solves (in another thread or in
//   momentumd), so the solve and its transport are real delay.
#include <ostream>
#include <string>
#include <vector>

#include "momentum/client/loop_steering.hpp"
#include "momentum/controller/closed_loop.hpp"
#include "momentum/controller_config.pb.h"
#include "momentum/model/mass_change.hpp"
#include "momentum/model/model.hpp"
#include "momentum/plan.pb.h"
#include "momentum/task.pb.h"
#include "momentum/tracking_log.pb.h"
#include "replan_planner.hpp"

namespace momentum::controller::app {

// A goal that moves while the robot runs: an end effector's position goal moves by `displacement`
// (m, {I}) at `speed` (m/s) from plant time `start`; or, with an empty name, the base goal jumps
// by `displacement` (x, y) at `start`.
struct GoalChange {
  std::string end_effector;
  double start = 0.0;
  Vector3 displacement = Vector3::Zero();
  double speed = 0.0;
};

// Where a re-plan starts: the executing plan's state at the stamp, plus the measured deviation from
// it of
// - kDeviatedBase (the default): the base (ball, lean, yaw), when it is off the plan by more than the
//   tracking controller corrects by itself (2 cm, 0.1 m/s, 1.1 deg, 5.7 deg/s, 2.9 deg of yaw: a
//   push); within that, none. Carrying every small deviation of the base over wiped out the
//   controller's feedback on the ball, plan after plan, and after a few late plans the robot crept:
//   reach_double pushed with 200 N drifted from 1 cm to 5-8 cm off its goals over 6 s (lock-step,
//   real solve times), where this ends at 0.7 cm.
// - kMeasuredBase: the base's, always. Why not the arms': re-planning from the arms' measured state
//   folds a sag at a torque limit into the next plan, with no feedback left to correct it, and it
//   drifted (reach_single pushed with 150 N ended 37 cm from its goal).
// - kMeasured: every coordinate; kPlan: none (the plan re-optimized along itself, for goal changes).
// Whatever the setting, the first re-plan with a new estimate of the robot's masses starts from
// its whole measured state (the arms' deviation was the old model's error).
enum class ReplanStart { kMeasuredBase, kDeviatedBase, kMeasured, kPlan };

struct ReplanSettings {
  bool replan = true;       // false: the first plan alone, tracked (today's offline execution)
  bool wall_clock = false;  // the plant at real time while solves run (false: lock-step)
  double rate = 10.0;       // Hz of plant time
  bool shift = true;        // warm starts advanced along time (false: as solved)
  ReplanStart start = ReplanStart::kDeviatedBase;
  int intervals = 0;  // the grid of every plan over the task's horizon (0: the task's)
  // > 0: a shrinking horizon: every re-plan ends where the task's does (its horizon after the start),
  // but no sooner than this many seconds after its stamp, on the same intervals (a finer step).
  // 0: receding, the task's horizon from every stamp (a goal the cost approaches lazily, e.g. a
  // reach after a push, is approached as lazily by every re-plan, and never reached). The default,
  // 2 s: with 1 s, reach_double pushed with 200 N stayed 5 cm off its goal (the last second of a
  // plan too short for its cost to take the arms there); with 2 s every scenario ended within 1 cm
  // (README).
  double shrink_to = 2.0;
  double solve_time = -1.0;  // s a solve is taken to last (< 0: as measured, lock-step in real solve time)
  // Each re-plan's CPU budget is 85 % of the period (the rest: the last iteration's overshoot and
  // the transport), so that a re-plan that would come late stops as TIMEOUT and the next one starts
  // warm from its iterate. Through momentumd at the wall clock it took the disturbed runs' solve p95
  // from 53-205 ms to 56-93 ms, with no plan late (README). Not with a fixed solve_time.
  bool budget = true;
  // s: after a large change of the mass estimate (a payload found in a hand, the body's COM found
  // off) the re-plan is solved cold and takes over this long after it is asked for, its budget 85 %
  // of that (at least a period): from the old model's plans a warm re-plan of reach_single with 3 kg
  // found in the hand took 74 iterations, cold 16-28 (README).
  double model_change_lead = 0.4;
  double duration = 0.0;  // s of plant time (0: the horizon plus the settle time)
  // s without a plan taking over (all late or failed) after which the robot balances in place, and
  // re-plans start from its whole measured state; 0: never (the last plan runs to its end).
  double hold_after = 2.0;
  // Plans made with what the robot is estimated to carry (MassEstimator: a payload in each hand, the
  // body's COM), once the estimate has settled and differs from the URDF's by a change worth planning.
  bool estimate_mass = true;
  std::vector<GoalChange> goal_changes;
  std::ostream* live = nullptr;  // a status line every status_period of plant time (replanStatusLine)
  // Goals and cancels from other processes (rt/momentum/loop_goal), taken every tick; what the loop
  // did with each goes to `log`, one line each.
  client::LoopGoalInbox* steering = nullptr;
  std::ostream* steering_log = nullptr;
  // When set: the executed motion at the report rate and every plan that took over (the first too),
  // on the run's clock, for `momentum report --tracking`.
  TrackingLog* record = nullptr;
  double status_period = 1.0;  // s
};

struct ReplanResult {
  std::string task_name;
  bool fallen = false;
  double end_time = 0.0;                   // s of plant time
  double max_lean = 0.0;                   // rad
  std::vector<std::string> end_effectors;  // those with a position goal
  std::vector<double> final_goal_error;    // m, at the end, against the goal as it was then
  std::vector<double> rms_tracking_error;  // m, against the executing plan, over the run
  double final_base_error = -1.0;          // m, the ball against the base goal (< 0: the task has none)
  double settled_at = -1.0;                // s: every goal within 1 cm from then on (< 0: never)
  int replans = 0, used = 0, late = 0, not_ok = 0;
  std::string first_not_ok;        // the first not-OK re-plan's plant time, status and message
  double held_at = -1.0;           // s of plant time the robot began to balance in place without a plan (< 0: never)
  std::vector<double> solve_ms;    // every re-plan's solve (the planner's wall time)
  std::vector<double> latency_ms;  // from its request to its answer in the loop (transport and queue too)
  std::vector<int> iterations;     // and Ipopt iterations
  std::string planner;             // where the plans were solved
  plan::Plan first_plan;           // the plan the run began with
  std::vector<MassChange> mass_changes;    // the last plans' (estimated) mass changes
  int goals_taken = 0, goals_refused = 0;  // from steering
  double cancelled_at = -1.0;              // s of plant time a cancel came (< 0: none)
  int estimator_ticks = 0;                 // the estimator's, and of them
  int estimator_left_out = 0;              // left out as disturbed (a push)
  int estimator_too_fast = 0;              // left out for their acceleration
};

// The task's first plan is solved cold before the run (the robot waits for it at its start).
// Throws std::runtime_error when that plan is not OK.
// The loop's pacing is loop_options.realtime_factor's in lock-step; the wall clock paces at 1.
ReplanResult runReplanLoop(const Model& model, const std::string& urdf_path, const ControllerConfig& config,
                           const ClosedLoopOptions& loop_options, task::Task task, const ReplanSettings& settings,
                           ReplanPlanner& planner);

// The run so far at plant time t, in one line: plans used and late, the last answer's solve time
// and delay, the lean, each goal's distance.
std::string replanStatusLine(const ReplanResult& so_far, double t, double lean);

// One line of the result, as `momentum-controller replan` prints it.
std::string replanSummary(const ReplanResult& r, const ReplanSettings& settings);

}  // namespace momentum::controller::app
