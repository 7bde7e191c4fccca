#include "momentum/planner/task_validation.hpp"

#include <cmath>

#include "momentum/task_fields.hpp"

namespace momentum {
namespace {

struct Invalid {
  std::string reason;
};

void check(bool ok, const std::string& reason) {
  if (!ok) throw Invalid{reason};
}

void checkFinite(double v, const std::string& field) { check(std::isfinite(v), field + " is not finite"); }

void checkWeight(double v, const std::string& field) {
  checkFinite(v, field);
  check(v >= 0.0 && v <= kMaxWeight, field + " must be in [0, 1e8], got " + std::to_string(v));
}

Vector3 vec(const geometry::Vec3& v, const std::string& field) {
  checkFinite(v.x(), field + ".x");
  checkFinite(v.y(), field + ".y");
  checkFinite(v.z(), field + ".z");
  return {v.x(), v.y(), v.z()};
}

Vector3 weights(const geometry::Vec3& v, const std::string& field) {
  checkWeight(v.x(), field + ".x");
  checkWeight(v.y(), field + ".y");
  checkWeight(v.z(), field + ".z");
  return {v.x(), v.y(), v.z()};
}

VectorX stateVector(const google::protobuf::RepeatedField<double>& values, int n, const std::string& field) {
  if (values.empty()) return VectorX::Zero(n);
  check(values.size() == n, field + " needs " + std::to_string(n) + " values, got " + std::to_string(values.size()));
  VectorX out(n);
  for (int i = 0; i < n; ++i) {
    checkFinite(values[i], field + "[" + std::to_string(i) + "]");
    out[i] = values[i];
  }
  return out;
}

constexpr size_t kMaxNameLength = 256;  // task and frame names, so that messages stay small
constexpr int kMaxMassChanges = 64;     // more than a robot has links

// Names travel on in protobuf strings, JSON plans and log lines: they must be UTF-8.
bool validUtf8(const std::string& s) {
  size_t i = 0;
  while (i < s.size()) {
    const auto c = static_cast<unsigned char>(s[i]);
    const int extra = c < 0x80 ? 0 : (c >> 5) == 0x6 ? 1 : (c >> 4) == 0xE ? 2 : (c >> 3) == 0x1E ? 3 : -1;
    if (extra < 0 || i + static_cast<size_t>(extra) >= s.size() + (extra > 0 ? 0 : 1)) return false;
    for (int k = 1; k <= extra; ++k) {
      if ((static_cast<unsigned char>(s[i + static_cast<size_t>(k)]) >> 6) != 0x2) return false;
    }
    i += static_cast<size_t>(extra) + 1;
  }
  return true;
}

PlanningProblem build(const Model& model, const task::Task& given) {
  PlanningProblem p;
  const int knots = task::deprecatedKnots(given);
  check(given.intervals() == 0 || knots == 0 || given.intervals() == knots,
        "intervals (" + std::to_string(given.intervals()) + ") and its deprecated name knots (" +
            std::to_string(knots) + ") disagree");
  const task::Task task = applyTaskDefaults(given, &p.warnings);
  const int n = model.nq();
  check(task.name().size() <= kMaxNameLength,
        "name is " + std::to_string(task.name().size()) + " characters long; at most 256 are allowed");
  check(validUtf8(task.name()), "name is not valid UTF-8");
  p.name = task.name();
  check(task.intervals() >= kMinIntervals && task.intervals() <= kMaxIntervals,
        "intervals must be in [2, 1000], got " + std::to_string(task.intervals()));
  p.intervals = task.intervals();
  checkFinite(task.dt(), "dt");
  check(task.dt() > 0.0 && task.dt() <= 10.0, "dt must be in (0, 10] s, got " + std::to_string(task.dt()));
  p.dt = task.dt();

  const auto& init = task.initial_state();
  check(!init.from_robot(),
        "initial_state.from_robot: the robot's state is only known to momentumd (from rt/joint_states)");
  p.q0 = init.q().empty() ? model.neutral_pose : stateVector(init.q(), n, "initial_state.q");
  p.qd0 = stateVector(init.qd(), n, "initial_state.qd");
  p.qdd0 = stateVector(init.qdd(), n, "initial_state.qdd");
  const auto names = model.jointNames();
  for (int i = 0; i < n; ++i) {
    const std::string& j = names[static_cast<size_t>(i)];
    check(p.q0[i] >= model.limits.q_lower[i] && p.q0[i] <= model.limits.q_upper[i],
          "initial_state.q of " + j + " (" + std::to_string(p.q0[i]) + ") is outside its limits");
    check(std::abs(p.qd0[i]) <= model.limits.qd_max[i], "initial_state.qd of " + j + " exceeds its velocity limit");
    check(std::abs(p.qdd0[i]) <= model.limits.qdd_max[i],
          "initial_state.qdd of " + j + " exceeds its acceleration limit");
  }

  for (int i = 0; i < task.end_effectors_size(); ++i) {
    const auto& g = task.end_effectors(i);
    const std::string field = "end_effectors[" + std::to_string(i) + "]";
    EndEffectorObjective o;
    check(g.name().size() <= kMaxNameLength, field + ".name is longer than 256 characters");
    check(validUtf8(g.name()), field + ".name is not valid UTF-8");
    o.end_effector = model.endEffectorIndex(g.name());
    check(o.end_effector >= 0, field + ": unknown end effector '" + g.name() + "'");
    for (const auto& other : p.end_effectors) {
      check(other.end_effector != o.end_effector, field + ": end effector '" + g.name() + "' has two goals");
    }
    o.position = vec(g.position(), field + ".position");
    o.position_weight = weights(g.position_weight(), field + ".position_weight");
    if (g.has_orientation()) {
      const auto& qt = g.orientation();
      Eigen::Vector4d c(qt.x(), qt.y(), qt.z(), qt.w());
      check(c.allFinite(), field + ".orientation is not finite");
      check(std::abs(c.norm() - 1.0) < 1e-3, field + ".orientation must be a unit quaternion (x, y, z, w)");
      o.orientation = Eigen::Quaterniond(c[3], c[0], c[1], c[2]).normalized();
      o.orientation_weight = weights(g.orientation_weight(), field + ".orientation_weight");
    } else {
      check(!g.has_orientation_weight() || weights(g.orientation_weight(), field).maxCoeff() == 0.0,
            field + ".orientation_weight is set without an orientation goal");
    }
    p.end_effectors.push_back(o);
  }

  p.base_goal = {task.base().x(), task.base().y()};
  checkFinite(task.base().x(), "base.x");
  checkFinite(task.base().y(), "base.y");
  checkWeight(task.base().weight_x(), "base.weight_x");
  checkWeight(task.base().weight_y(), "base.weight_y");
  p.base_weight = {task.base().weight_x(), task.base().weight_y()};

  p.momentum_rate_weight << weights(task.balance().momentum_rate_linear(), "balance.momentum_rate_linear"),
      weights(task.balance().momentum_rate_angular(), "balance.momentum_rate_angular");
  checkWeight(task.balance().com_over_contact(), "balance.com_over_contact");
  p.com_weight = task.balance().com_over_contact();

  const auto& qw = task.joint_acceleration_weight();
  check(qw.size() == 0 || qw.size() == 1 || qw.size() == n,
        "joint_acceleration_weight needs 1 or " + std::to_string(n) + " values, got " + std::to_string(qw.size()));
  p.joint_acceleration_weight = VectorX::Constant(n, qw[0]);
  for (int i = 0; i < qw.size(); ++i) checkWeight(qw[i], "joint_acceleration_weight[" + std::to_string(i) + "]");
  if (qw.size() == n) {
    for (int i = 0; i < n; ++i) p.joint_acceleration_weight[i] = qw[i];
  }

  checkFinite(task.friction_coefficient(), "friction_coefficient");
  check(task.friction_coefficient() >= 0.0 && task.friction_coefficient() <= 10.0,
        "friction_coefficient must be in [0, 10]");
  p.friction_coefficient = task.friction_coefficient();

  checkWeight(task.terminal_weight(), "terminal_weight");
  p.terminal_weight = task.terminal_weight();
  checkWeight(task.joint_jerk_weight(), "joint_jerk_weight");
  p.joint_jerk_weight = task.joint_jerk_weight();

  check(task.mass_changes_size() <= kMaxMassChanges, "mass_changes has " + std::to_string(task.mass_changes_size()) +
                                                         " entries, at most " + std::to_string(kMaxMassChanges) +
                                                         " are allowed");
  for (int i = 0; i < task.mass_changes_size(); ++i) {
    const auto& c = task.mass_changes(i);
    const std::string field = "mass_changes[" + std::to_string(i) + "]";
    check(c.link().size() <= kMaxNameLength, field + ".link is longer than 256 characters");
    check(validUtf8(c.link()), field + ".link is not valid UTF-8");
    const int frame = model.frameIndex(c.link());
    check(frame >= 0, field + ": unknown link '" + c.link() + "'");
    check(model.frames[static_cast<size_t>(frame)].body >= model.body_index,
          field + ": the mass of the ball link '" + c.link() + "' is fixed by the rolling model");
    const MassChange change{c.link(), c.added_mass(), Vector3(c.x(), c.y(), c.z())};
    const std::string error = massChangeError(change);
    check(error.empty(), field + " of '" + c.link() + "': " + error);
    for (const auto& other : p.mass_changes)
      check(other.link != c.link(), field + ": link '" + c.link() + "' has two changes");
    p.mass_changes.push_back(change);
  }

  const auto& s = task.solver();
  // A binary or wire task may carry an enum number the schema does not know: name it, do not guess.
  check(task::SolverOptions::Hessian_IsValid(s.hessian()),
        "solver.hessian has no value " + std::to_string(s.hessian()));
  check(task::SolverOptions::Discretization_IsValid(s.discretization()),
        "solver.discretization has no value " + std::to_string(s.discretization()));
  check(task::SolverOptions::LinearSolver_IsValid(s.linear_solver()),
        "solver.linear_solver has no value " + std::to_string(s.linear_solver()));
  check(task::Task::ActuatorLimits_IsValid(task.actuator_limits()),
        "actuator_limits has no value " + std::to_string(task.actuator_limits()));
  check(task::Task::SelfCollision_IsValid(task.self_collision()),
        "self_collision has no value " + std::to_string(task.self_collision()));
  // Stamps as ROS's builtin_interfaces/Time carries them (int32 seconds).
  checkFinite(task.start_time(), "start_time");
  check(task.start_time() >= 0.0 && task.start_time() < 2147483647.0,
        "start_time must be in [0, 2^31) s since the epoch");
  switch (s.hessian()) {
    case task::SolverOptions::LIMITED_MEMORY:
      p.hessian = HessianMode::kLimitedMemory;
      break;
    case task::SolverOptions::GAUSS_NEWTON:
      p.hessian = HessianMode::kGaussNewton;
      break;
    default:
      p.hessian = HessianMode::kExact;
      break;
  }
  checkFinite(s.time_budget(), "solver.time_budget");
  check(s.time_budget() >= 0.0 && s.time_budget() <= 3600.0, "solver.time_budget must be in [0, 3600] s");
  p.time_budget = s.time_budget();
  check(s.max_iterations() >= 0, "solver.max_iterations must be >= 0");
  p.max_iterations = s.max_iterations();
  checkFinite(s.tolerance(), "solver.tolerance");
  check(s.tolerance() >= 0.0 && s.tolerance() < 1.0, "solver.tolerance must be in [0, 1)");
  p.tolerance = s.tolerance();
  p.warm_start = s.warm_start();
  checkFinite(s.warm_start_shift(), "solver.warm_start_shift");
  check(s.warm_start_shift() >= 0.0 && s.warm_start_shift() <= 3600.0,
        "solver.warm_start_shift must be in [0, 3600] s");
  p.warm_start_shift = s.warm_start_shift();
  p.linear_solver = s.linear_solver() == task::SolverOptions::LINEAR_SOLVER_DEFAULT ? TaskDefaults::linear_solver
                    : s.linear_solver() == task::SolverOptions::MUMPS               ? LinearSolver::kMumps
                                                                                    : LinearSolver::kSupernodal;
  p.formulation.discretization =
      s.discretization() == task::SolverOptions::BACKWARD_EULER    ? Discretization::kBackwardEuler
      : s.discretization() == task::SolverOptions::HERMITE_SIMPSON ? Discretization::kHermiteSimpson
                                                                   : Discretization::kCubic;
  p.formulation.actuator_limits = task.actuator_limits() == task::Task::ACTUATOR_LIMITS_DEFAULT
                                      ? TaskDefaults::actuator_limits
                                      : task.actuator_limits() == task::Task::WITHIN_LIMITS;
  p.formulation.self_collision = task.self_collision() == task::Task::SELF_COLLISION_DEFAULT
                                     ? TaskDefaults::self_collision
                                     : task.self_collision() == task::Task::AVOID_COLLISION;
  return p;
}

}  // namespace

task::Task applyTaskDefaults(task::Task task, std::vector<std::string>* warnings) {
  using D = TaskDefaults;
  if (task.intervals() == 0 && task::deprecatedKnots(task) != 0) {
    task.set_intervals(task::horizonIntervals(task));
    if (warnings != nullptr) {
      warnings->push_back("the task field 'knots' is deprecated: it is the number of intervals N; use 'intervals'");
    }
  }
  task::clearDeprecatedKnots(&task);
  if (task.joint_acceleration_weight().empty()) task.add_joint_acceleration_weight(D::joint_acceleration_weight);
  if (task.friction_coefficient() == 0.0) task.set_friction_coefficient(D::friction_coefficient);
  if (task.terminal_weight() == 0.0) task.set_terminal_weight(D::terminal_weight);
  auto* s = task.mutable_solver();
  if (s->time_budget() == 0.0) s->set_time_budget(D::time_budget);
  if (s->max_iterations() == 0) s->set_max_iterations(D::max_iterations);
  if (s->tolerance() == 0.0) s->set_tolerance(D::tolerance);
  return task;
}

std::variant<PlanningProblem, std::string> validateTask(const Model& model, const task::Task& task) {
  try {
    return build(model, task);
  } catch (const Invalid& e) {
    return e.reason;
  }
}

}  // namespace momentum
