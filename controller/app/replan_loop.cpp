#include "replan_loop.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iomanip>
#include <memory>
#include <numeric>
#include <sstream>
#include <stdexcept>
#include <variant>

#include "dart_plant.hpp"
#include "momentum/common/quantile.hpp"
#include "momentum/controller/mass_estimator.hpp"
#include "momentum/planner/task_validation.hpp"
#include "momentum/transport/request_checks.hpp"
#include "tracking_log_record.hpp"

namespace momentum::controller::app {

namespace {

constexpr double kSettledDistance = 0.01;  // m: a goal reached (the tasks' 1 cm)

// A position goal of the task: the link whose origin the plant reports, and where it should be.
struct Goal {
  std::string name, link;
  size_t index = 0;  // the end effector's, in the model (and in TrackingSample's errors)
  Vector3 position;
};

std::vector<Goal> goalsOf(const Model& model, const task::Task& task) {
  std::vector<Goal> goals;
  const std::vector<std::string> links = endEffectorLinks(model);
  for (const auto& ee : task.end_effectors()) {
    if (!ee.has_position()) continue;
    for (size_t j = 0; j < model.end_effectors.size(); ++j) {
      if (model.end_effectors[j].name == ee.name()) {
        goals.push_back({ee.name(), links[j], j, Vector3(ee.position().x(), ee.position().y(), ee.position().z())});
      }
    }
  }
  return goals;
}

// How far the goal of `end_effector` ("" for the base) has moved by plant time t.
Vector3 goalDisplacement(const std::vector<GoalChange>& changes, const std::string& end_effector, double t) {
  Vector3 d = Vector3::Zero();
  for (const auto& change : changes) {
    if (t < change.start || change.end_effector != end_effector) continue;
    const double length = change.displacement.norm();
    const double share =
        change.speed > 0.0 && length > 0.0 ? std::min(1.0, change.speed * (t - change.start) / length) : 1.0;
    d += share * change.displacement;
  }
  return d;
}

// The task's goals as they are at plant time t.
task::Task goalsAt(const task::Task& task, const std::vector<GoalChange>& changes, double t) {
  task::Task now = task;
  const Vector3 base = goalDisplacement(changes, "", t);
  now.mutable_base()->set_x(now.base().x() + base.x());
  now.mutable_base()->set_y(now.base().y() + base.y());
  for (auto& ee : *now.mutable_end_effectors()) {
    if (!ee.has_position()) continue;
    const Vector3 d = goalDisplacement(changes, ee.name(), t);
    ee.mutable_position()->set_x(ee.position().x() + d.x());
    ee.mutable_position()->set_y(ee.position().y() + d.y());
    ee.mutable_position()->set_z(ee.position().z() + d.z());
  }
  return now;
}

// The task started from a state (q̈[0] is the plan's to choose: 0 is only its starting value).
void setInitialState(task::Task& task, const VectorX& q, const VectorX& qd) {
  auto* initial = task.mutable_initial_state();
  initial->clear_q();
  initial->clear_qd();
  initial->clear_qdd();
  for (int i = 0; i < q.size(); ++i) {
    initial->add_q(q[i]);
    initial->add_qd(qd[i]);
    initial->add_qdd(0.0);
  }
}

// Of the period, a re-plan's CPU budget (--budget): the rest for the iteration that overshoots it
// (the budget is checked once per iteration) and the answer's transport, so that it arrives on time.
constexpr double kBudgetShare = 0.85;

// A change worth planning with: what the estimate says beyond what fast motion alone makes it say
// (a base goal jumping 0.5 m gave 0.16 kg in an empty hand).
constexpr double kSignificantPayload = 0.25;  // kg
constexpr double kSignificantShift = 0.003;   // m
// And then a change of it worth a new model (a new NLP): 0.14 kg short of a 3 kg payload in the
// plans left the hand swinging 3 cm.
constexpr double kPayloadResolution = 0.05;  // kg
constexpr double kShiftResolution = 0.001;   // m
// A change so large that the old model's plans break the new one's limits (settings.
// model_change_lead): a payload found in a hand, the body's COM found off. The estimate's later
// refinements, and the few millimetres base_goal's motion makes the COM estimate wander, are
// re-planned warm within a period.
constexpr double kLargePayloadChange = 1.0;  // kg
constexpr double kLargeShiftChange = 0.01;   // m

// The estimate's changes that differ from the URDF by a significant change.
std::vector<MassChange> significant(const std::vector<MassChange>& estimate) {
  std::vector<MassChange> out;
  for (const auto& c : estimate) {
    if (c.added_mass >= kSignificantPayload || c.shift.norm() >= kSignificantShift) out.push_back(c);
  }
  return out;
}

// Whether some link's change differs between a and b by at least these (a link missing from one
// has none there).
bool differBy(const std::vector<MassChange>& a, const std::vector<MassChange>& b, double payload, double shift) {
  const auto of = [](const std::vector<MassChange>& changes, const std::string& link) {
    const auto it = std::find_if(changes.begin(), changes.end(), [&](const MassChange& c) { return c.link == link; });
    return it == changes.end() ? MassChange{link} : *it;
  };
  const auto differs = [&](const MassChange& c, const std::vector<MassChange>& other) {
    const MassChange o = of(other, c.link);
    return std::abs(c.added_mass - o.added_mass) >= payload || (c.shift - o.shift).norm() >= shift;
  };
  return std::any_of(a.begin(), a.end(), [&](const MassChange& c) { return differs(c, b); }) ||
         std::any_of(b.begin(), b.end(), [&](const MassChange& c) { return differs(c, a); });
}

// The task's mass changes with the estimated ones in place of its own for the same links (the
// estimate is of the whole change from the URDF; the task's changes of other links stay).
void setMassChanges(task::Task& task, const std::vector<MassChange>& estimated,
                    const std::vector<std::string>& estimated_links) {
  auto* changes = task.mutable_mass_changes();
  for (int i = changes->size() - 1; i >= 0; --i) {
    const std::string& link = changes->Get(i).link();
    if (std::find(estimated_links.begin(), estimated_links.end(), link) != estimated_links.end()) {
      changes->DeleteSubrange(i, 1);
    }
  }
  for (const auto& c : estimated) {
    auto* m = task.add_mass_changes();
    m->set_link(c.link);
    m->set_added_mass(c.added_mass);
    m->set_x(c.shift.x());
    m->set_y(c.shift.y());
    m->set_z(c.shift.z());
  }
}

// Whether the base is off the executing plan by more than the tracking controller corrects by itself
// (a push): then the re-plan starts from the base's measured state, else from the plan's.
bool baseDeviated(const VectorX& dq, const VectorX& dqd) {
  constexpr double kBall = 0.02, kBallSpeed = 0.1;              // m, m/s
  constexpr double kLean = 0.02, kLeanRate = 0.1, kYaw = 0.05;  // rad, rad/s
  return std::hypot(dq[kBallX], dq[kBallY]) > kBall || std::hypot(dqd[kBallX], dqd[kBallY]) > kBallSpeed ||
         std::hypot(dq[kLeanX], dq[kLeanY]) > kLean || std::hypot(dqd[kLeanX], dqd[kLeanY]) > kLeanRate ||
         std::abs(dq[kYaw]) > kYaw;
}

// A predicted state may overshoot a limit the task validation enforces: kept within them.
void clampToLimits(const Model& model, VectorX& q, VectorX& qd) {
  for (int i = 0; i < q.size(); ++i) {
    q[i] = std::clamp(q[i], model.limits.q_lower[i], model.limits.q_upper[i]);
    qd[i] = std::clamp(qd[i], -model.limits.qd_max[i], model.limits.qd_max[i]);
  }
}

}  // namespace

ReplanResult runReplanLoop(const Model& model, const std::string& urdf_path, const ControllerConfig& config,
                           const ClosedLoopOptions& loop_options, task::Task task, const ReplanSettings& settings,
                           ReplanPlanner& planner) {
  const double horizon = task.dt() * task.intervals();
  if (settings.intervals > 0) {
    task.set_intervals(settings.intervals);
    task.set_dt(horizon / settings.intervals);
  }
  ReplanResult result;
  result.task_name = task.name();
  result.planner = planner.name();
  const plan::Plan first = solveNow(planner, task);
  if (first.statistics().status() != plan::OK || first.knots_size() == 0) {
    throw std::runtime_error("the first plan of " + task.name() + " ended " +
                             plan::Status_Name(first.statistics().status()) + ": " + first.statistics().message());
  }
  result.first_plan = first;
  auto reference = std::make_shared<const PlanReference>(first, model.nq(), model.nu());
  DartPlant plant(model, urdf_path, config.simulation());
  VectorX q_now(model.nq()), qd_now(model.nq()), q_then(model.nq()), qd_then(model.nq()), u(model.nu());
  reference->sample(0.0, q_now, qd_now, u);
  plant.reset(q_now, qd_now);
  TrackingController controller(model, config);
  controller.hold(q_now);
  TrackingMonitor monitor(model, endEffectorLinks(model));
  MassEstimatorOptions estimator_options;
  estimator_options.payload_links = endEffectorLinks(model);
  estimator_options.body_link = model.bodies[static_cast<size_t>(model.body_index)].name;
  MassEstimator estimator(model, estimator_options);
  std::vector<std::string> estimated_links = estimator_options.payload_links;
  estimated_links.push_back(estimator_options.body_link);
  VectorX tick_q(model.nq()), tick_qd(model.nq());  // each tick's start

  std::vector<Goal> goals;
  std::vector<double> tracking_sq;
  bool has_base_goal = false;
  int samples = 0;
  // The task's goals as the run judges them (again when another process changes them).
  auto takeGoals = [&] {
    goals = goalsOf(model, task);
    result.end_effectors.clear();
    for (const auto& g : goals) result.end_effectors.push_back(g.name);
    result.final_goal_error.assign(goals.size(), 0.0);
    tracking_sq.assign(goals.size(), 0.0);
    samples = 0;
    has_base_goal = task.base().weight_x() > 0.0 || task.base().weight_y() > 0.0;
    result.final_base_error = -1.0;
  };
  takeGoals();
  double last_off_goal = 0.0;
  double lean = 0.0;  // rad, now
  ClosedLoopOptions options = loop_options;
  options.settle_time = 1e9;  // the run ends at its duration, not at a plan's end
  if (settings.wall_clock) options.realtime_factor = 1.0;
  options.on_sample = [&](const TrackingSample& sample, const Plant& p, const VectorX&, bool) {
    lean = sample.lean;
    result.max_lean = std::max(result.max_lean, sample.lean);
    bool off_goal = false;
    for (size_t g = 0; g < goals.size(); ++g) {
      const Vector3 goal = goals[g].position + goalDisplacement(settings.goal_changes, goals[g].name, p.time());
      result.final_goal_error[g] = (p.linkPosition(goals[g].link) - goal).norm();
      off_goal = off_goal || result.final_goal_error[g] > kSettledDistance;
      const double tracking = sample.end_effector_errors[goals[g].index];
      tracking_sq[g] += tracking * tracking;
    }
    if (has_base_goal) {
      const Vector3 goal =
          Vector3(task.base().x(), task.base().y(), 0.0) + goalDisplacement(settings.goal_changes, "", p.time());
      result.final_base_error = Eigen::Vector2d(p.q()[kBallX] - goal.x(), p.q()[kBallY] - goal.y()).norm();
      off_goal = off_goal || result.final_base_error > kSettledDistance;
    }
    if (off_goal) last_off_goal = p.time();
    ++samples;
    if (settings.record != nullptr) appendSample(*settings.record, p.time(), sample, p);
  };
  ClosedLoop loop(plant, controller, monitor, options);
  loop.schedule(reference, 0.0);
  if (settings.record != nullptr) {
    settings.record->set_task_name(task.name());
    for (const auto& name : model.jointNames()) settings.record->add_joint_names(name);
    appendReplan(*settings.record, 0.0, first);
  }
  // At the wall clock, plant time is paced from here: the epoch time of plant time 0, for the plans'
  // start_time (their trajectories' header.stamp).
  const double epoch_at_zero =
      std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count() - plant.time();

  const double duration = settings.duration > 0.0 ? settings.duration : horizon + config.settle_time();
  const double period = 1.0 / settings.rate;
  double plan_origin = 0.0;    // plant time of the executing plan's t = 0
  double solved_origin = 0.0;  // plant time of the t = 0 of the planner's last solution (its next warm start)
  double next_replan = period;
  double last_taken_over = 0.0;  // plant time the last plan was scheduled to take over
  bool holding = false;          // balancing in place: no plan took over for hold_after
  // The re-plan in flight: when it was asked for (plant and wall time) and the stamp it is for.
  struct Request {
    bool active = false;
    double asked_at = 0.0, stamp = 0.0;
    std::chrono::steady_clock::time_point wall;
  } request;

  auto ask = [&](double t) {
    // The state predicted at the plan's stamp, one period on (after a large change of the mass
    // estimate, model_change_lead on): the executing plan's there, with the measured deviation
    // from it (of the base, or of every coordinate) carried over.
    // A new estimate of what the robot carries: this re-plan starts from the whole measured state,
    // since the arms' deviation from the plans was the old model's error (once the plans knew a
    // 3 kg payload, starting them from the plans' arms left a 3 cm swing for seconds).
    bool new_model = false, large_change = false;
    if (settings.estimate_mass && t > estimator_options.settle) {
      const std::vector<MassChange> estimate = significant(estimator.changes());
      if (differBy(estimate, result.mass_changes, kPayloadResolution, kShiftResolution)) {
        large_change = differBy(estimate, result.mass_changes, kLargePayloadChange, kLargeShiftChange);
        result.mass_changes = estimate;
        new_model = true;
      }
    }
    // After a large change the re-plan is solved cold and stamped model_change_lead ahead, with its
    // budget from that lead: the old plans break the new model's limits (3 kg in the hand: the arm
    // torques over theirs at every knot), and from them a warm re-plan took 74 iterations, cold
    // 16-28; in 85 % of one period it stopped at its budget 8-21 times in a row, and the estimate,
    // made meanwhile from an arm swinging on the old plan, ended 0.2 kg short.
    const double lead = large_change ? std::max(period, settings.model_change_lead) : period;
    const double stamp = t + lead;
    reference->sample(t - plan_origin, q_now, qd_now, u);
    reference->sample(stamp - plan_origin, q_then, qd_then, u);
    VectorX q = q_then, qd = qd_then;
    int from_robot = settings.start == ReplanStart::kMeasured || new_model ? model.nq()
                     : settings.start == ReplanStart::kMeasuredBase        ? kBaseDofs
                                                                           : 0;
    if (settings.start == ReplanStart::kDeviatedBase && !new_model) {
      from_robot = baseDeviated(plant.q() - q_now, plant.qd() - qd_now) ? kBaseDofs : 0;
    }
    q.head(from_robot) += plant.q().head(from_robot) - q_now.head(from_robot);
    qd.head(from_robot) += plant.qd().head(from_robot) - qd_now.head(from_robot);
    if (holding) {
      // Balancing in place the robot follows no plan: it starts from where it stands.
      q = plant.q();
      qd = plant.qd();
    }
    clampToLimits(model, q, qd);
    task::Task next = goalsAt(task, settings.goal_changes, stamp);
    if (settings.shrink_to > 0.0) next.set_dt(std::max(settings.shrink_to, horizon - stamp) / next.intervals());
    setInitialState(next, q, qd);
    if (settings.estimate_mass && t > estimator_options.settle)
      setMassChanges(next, result.mass_changes, estimated_links);
    if (settings.wall_clock) next.set_start_time(epoch_at_zero + stamp);
    next.mutable_solver()->set_warm_start(!large_change);
    if (settings.shift) next.mutable_solver()->set_warm_start_shift(stamp - solved_origin);
    // Not with a fixed solve time: such a run must not depend on the machine's speed.
    if (settings.budget && settings.solve_time < 0.0) next.mutable_solver()->set_time_budget(kBudgetShare * lead);
    request = {true, t, stamp, std::chrono::steady_clock::now()};
    planner.start(next);
  };

  auto answered = [&](const plan::Plan& plan, double t) {
    request.active = false;
    const double measured = std::chrono::duration<double>(std::chrono::steady_clock::now() - request.wall).count();
    const double solve = settings.solve_time >= 0.0 ? settings.solve_time : measured;
    ++result.replans;
    result.latency_ms.push_back(measured * 1e3);
    result.solve_ms.push_back(plan.statistics().wall_time() * 1e3);
    result.iterations.push_back(plan.statistics().iterations());
    if (plan.knots_size() > 0) solved_origin = request.stamp;  // the planner keeps it as its next warm start
    // Late: it would arrive (lock-step) or arrived (wall clock) after its stamp; never executed late.
    bool taken_over = false;
    const bool late = settings.wall_clock ? t > request.stamp + 1e-9 : solve > request.stamp - request.asked_at + 1e-9;
    if (plan.statistics().status() != plan::OK) {
      ++result.not_ok;
      if (result.first_not_ok.empty()) {
        std::ostringstream what;
        what << std::fixed << std::setprecision(2) << "asked at " << request.asked_at
             << " s: " << plan::Status_Name(plan.statistics().status()) << " (" << plan.statistics().message() << ")";
        result.first_not_ok = what.str();
      }
    } else if (late) {
      ++result.late;
    } else {
      reference = std::make_shared<const PlanReference>(plan, model.nq(), model.nu());
      loop.scheduleReplan(reference, request.stamp);
      if (settings.record != nullptr) appendReplan(*settings.record, request.stamp, plan);
      plan_origin = request.stamp;
      last_taken_over = request.stamp;
      holding = false;
      ++result.used;
      taken_over = true;
    }
    // The planner was busy for the solve time; the next re-plan starts after it.
    next_replan =
        settings.wall_clock ? std::max(request.asked_at + period, t) : request.asked_at + std::max(period, solve);
    // A plan stamped further ahead (a new model's) is what the next re-plan starts from: it is
    // asked for once that plan has taken over.
    if (taken_over) next_replan = std::max(next_replan, request.stamp);
  };

  bool cancelled = false;
  auto log = [&](double t, const std::string& line) {
    if (settings.steering_log != nullptr)
      *settings.steering_log << std::fixed << std::setprecision(2) << "t " << t << " s: " << line << std::endl;
  };
  // A command from another process: new goals (validated as the task they make), or a cancel.
  auto steer = [&](const client::LoopCommand& command, double t) {
    if (command.cancel) {
      if (cancelled) return;
      cancelled = true;
      result.cancelled_at = t;
      if (request.active) planner.abandon();
      request.active = false;
      loop.holdInPlace();
      holding = true;
      log(t, "goal cancelled: balancing in place, no more re-plans");
      return;
    }
    task::Task changed = task;
    *changed.mutable_end_effectors() = command.goals.end_effectors();
    *changed.mutable_base() = command.goals.base();
    const auto validated = validateTask(model, changed);
    if (const auto* reason = std::get_if<std::string>(&validated)) {
      ++result.goals_refused;
      log(t, "goals refused: " + transport::logSafe(*reason));
      return;
    }
    if (cancelled) {
      ++result.goals_refused;
      log(t, "goals refused: the loop's goal was cancelled");
      return;
    }
    task = changed;
    takeGoals();
    ++result.goals_taken;
    next_replan = std::min(next_replan, t);  // re-planned for them at once
    log(t, "new goals taken");
  };

  double next_status = settings.status_period;
  while (plant.time() < duration) {
    const double t = plant.time();
    if (settings.steering != nullptr) {
      while (auto command = settings.steering->take()) steer(*command, t);
    }
    if (settings.live != nullptr && t >= next_status - 1e-9) {
      *settings.live << replanStatusLine(result, t, lean) << std::endl;
      next_status += settings.status_period;
    }
    if (request.active) {
      if (auto plan = planner.poll(std::chrono::milliseconds(0))) answered(*plan, t);
    }
    if (settings.replan && !cancelled && settings.hold_after > 0.0 && !holding &&
        t > last_taken_over + settings.hold_after) {
      loop.holdInPlace();
      holding = true;
      if (result.held_at < 0.0) result.held_at = t;
    }
    if (settings.replan && !cancelled && !request.active && t >= next_replan - 1e-9) {
      ask(t);
      if (!settings.wall_clock) answered(awaitAnswer(planner), t);  // simulated time waits for it
    }
    tick_q = plant.q();
    tick_qd = plant.qd();
    if (!loop.tick()) {
      result.fallen = true;
      break;
    }
    if (settings.estimate_mass) estimator.observe(tick_q, tick_qd, plant.appliedInputs(), plant.time() - t);
  }
  result.estimator_left_out = estimator.leftOut();
  result.estimator_too_fast = estimator.tooFast();
  result.estimator_ticks = estimator.observed() + estimator.leftOut() + estimator.tooFast();
  if (request.active) planner.abandon();
  result.end_time = plant.time();
  result.rms_tracking_error.resize(goals.size());
  for (size_t g = 0; g < goals.size(); ++g) {
    result.rms_tracking_error[g] = std::sqrt(tracking_sq[g] / std::max(samples, 1));
  }
  const bool reached = std::all_of(result.final_goal_error.begin(), result.final_goal_error.end(),
                                   [](double e) { return e <= kSettledDistance; }) &&
                       result.final_base_error <= kSettledDistance;
  result.settled_at = !result.fallen && reached ? last_off_goal : -1.0;
  return result;
}

std::string replanStatusLine(const ReplanResult& r, double t, double lean) {
  std::ostringstream out;
  out << std::fixed << std::setprecision(1) << "t " << t << " s: " << r.used << " plans used, " << r.late << " late, "
      << r.not_ok << " not OK";
  if (!r.solve_ms.empty()) {
    out << "; last solved in " << std::setprecision(0) << r.solve_ms.back() << " ms, answered after "
        << r.latency_ms.back() << " ms";
  }
  out << std::setprecision(1) << "; lean " << lean * 180.0 / M_PI << " deg";
  for (size_t g = 0; g < r.end_effectors.size(); ++g) {
    out << ", " << r.end_effectors[g] << " " << r.final_goal_error[g] * 100 << " cm";
  }
  if (r.final_base_error >= 0.0) out << ", ball " << r.final_base_error * 100 << " cm";
  for (const auto& c : r.mass_changes) {
    out << std::setprecision(2) << "; planned with " << c.link << " +" << c.added_mass << " kg";
    if (c.shift.norm() > 0.0) out << " COM (" << c.shift.x() * 100 << ", " << c.shift.y() * 100 << ") cm";
  }
  return out.str();
}

std::string replanSummary(const ReplanResult& r, const ReplanSettings& settings) {
  std::ostringstream out;
  out << std::fixed << std::setprecision(2) << r.task_name << (settings.replan ? " re-planned" : " offline") << ": "
      << (r.fallen ? "FALLEN" : "balanced") << " at " << r.end_time << " s, max lean " << r.max_lean * 180.0 / M_PI
      << " deg";
  for (size_t g = 0; g < r.end_effectors.size(); ++g) {
    out << ", " << r.end_effectors[g] << " " << r.final_goal_error[g] * 100 << " cm from its goal (rms "
        << r.rms_tracking_error[g] * 100 << " cm from its plan)";
  }
  if (r.final_base_error >= 0.0) out << ", ball " << r.final_base_error * 100 << " cm from its goal";
  out << ", settled "
      << (r.settled_at < 0.0 ? std::string("never") : "at " + std::to_string(r.settled_at).substr(0, 4) + " s");
  if (settings.replan) {
    std::vector<double> iterations(r.iterations.begin(), r.iterations.end());
    out << "; re-plans " << r.replans << ": " << r.used << " used, " << r.late << " late, " << r.not_ok << " not OK; "
        << static_cast<double>(r.used) / std::max(r.end_time, 1e-9) << " plans/s; solve p50 "
        << quantile(r.solve_ms, 0.5) << " p95 " << quantile(r.solve_ms, 0.95) << " max " << quantile(r.solve_ms, 1.0)
        << " ms; answered after p50 " << quantile(r.latency_ms, 0.5) << " p95 " << quantile(r.latency_ms, 0.95)
        << " ms (" << r.planner << (settings.wall_clock ? ", wall clock" : ", lock-step") << "); iterations p50 "
        << std::setprecision(0) << quantile(iterations, 0.5) << " max " << quantile(iterations, 1.0) << " total "
        << std::accumulate(iterations.begin(), iterations.end(), 0.0);
    if (!r.first_not_ok.empty()) out << "; first not OK " << r.first_not_ok;
    if (r.held_at >= 0.0) out << "; held in place without a plan from " << std::setprecision(2) << r.held_at << " s";
    if (r.goals_taken + r.goals_refused > 0) {
      out << "; goals from another process: " << r.goals_taken << " taken, " << r.goals_refused << " refused";
    }
    if (r.cancelled_at >= 0.0)
      out << "; cancelled at " << std::setprecision(2) << r.cancelled_at << " s, held in place";
    if (settings.estimate_mass) {
      out << "; planned with";
      if (r.mass_changes.empty()) out << " the URDF's masses";
      for (const auto& c : r.mass_changes) {
        out << std::setprecision(2) << " " << c.link << " +" << c.added_mass << " kg";
        if (c.shift.norm() > 0.0) out << " COM (" << c.shift.x() * 100 << ", " << c.shift.y() * 100 << ") cm";
      }
      out << " (estimator: of " << r.estimator_ticks << " ticks " << r.estimator_left_out << " left out as disturbed, "
          << r.estimator_too_fast << " as too fast)";
    }
  }
  return out.str();
}

}  // namespace momentum::controller::app
