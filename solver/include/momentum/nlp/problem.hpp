#pragma once
// A validated planning problem: what the optimizer needs, in the model's units and order.
// Built from a task file by planner/task_validation.hpp; every field is finite and in range.
#include <optional>
#include <string>
#include <vector>

#include "momentum/model/mass_change.hpp"
#include "momentum/spatial/spatial.hpp"

namespace momentum {

struct EndEffectorObjective {
  int end_effector = 0;  // index into Model::end_effectors
  Vector3 position = Vector3::Zero();
  Vector3 position_weight = Vector3::Zero();
  std::optional<Eigen::Quaterniond> orientation;
  Vector3 orientation_weight = Vector3::Zero();
};

// kExact: second derivatives of the whole Lagrangian; those of the kinematic model (COM, A(q) q̇,
// end-effector poses) by forward differences of their analytic gradients, the rest analytic.
// kGaussNewton: the kinematic model's curvature left out. kLimitedMemory: Ipopt's L-BFGS.
enum class HessianMode { kExact, kGaussNewton, kLimitedMemory };

// How the knots are joined in time (constraint_set.cpp). kCubic: q is a C² cubic spline through the
// knots (q̈ linear over each interval, q̇ by the trapezoid, q by the cubic's Taylor step), which is
// the curve the controller's Hermite interpolation of (q, q̇) draws; the momentum and its rate are
// the full model's A(q) q̇ and A(q) q̈ + Ȧ q̇ at every knot. kBackwardEuler: the paper's (12)-(15),
// with the momentum stepped by its own rate variables. kHermiteSimpson: q̈ quadratic over each
// interval through both knots' q̈ and a midpoint q̈ (Simpson steps; the midpoint's q̈ follows from
// the knots' q̇ and q̈, no variable), the knots' rows as kCubic's and the balance collocated at every
// midpoint as well; q is the quartic through both knots' (q, q̇) and the midpoint's q̈, which the
// controller draws.
enum class Discretization { kCubic, kBackwardEuler, kHermiteSimpson };

// The schemes whose h and ḣ are the full model's A(q) q̇ and A q̈ + Ȧ q̇ at every knot and which end
// at rest with q̇ = q̈ = 0 (every one but the paper's).
inline bool fullModelMomentumAtKnots(Discretization d) { return d != Discretization::kBackwardEuler; }

// The linear solver of Ipopt's KKT systems. kSupernodal: ours (solver/src/linear_solver/), a
// supernodal LDLᵀ ordered for the KKT's stage structure, thread-safe, the default; kMumps: Debian's
// MUMPS, one solve at a time per process (it keeps module-level state).
enum class LinearSolver { kSupernodal, kMumps };

// What a task's unset (zero) optional fields mean, in one place: PlanningProblem's initial values, task
// validation (planner/task_validation.hpp, applyTaskDefaults) and the tools read these.
struct TaskDefaults {
  static constexpr double friction_coefficient = 0.8;
  static constexpr double terminal_weight = 0.0;  // s; no terminal cost: the paper's, integrated
  static constexpr double joint_acceleration_weight = 1.0;
  static constexpr double joint_jerk_weight = 0.0;  // s²; no jerk cost: the paper's
  static constexpr double time_budget = 10.0;       // CPU seconds
  static constexpr int max_iterations = 3000;
  static constexpr double tolerance = 1e-6;  // Ipopt's tol
  static constexpr bool actuator_limits = true;
  static constexpr bool self_collision = true;
  static constexpr LinearSolver linear_solver = LinearSolver::kSupernodal;
};

// What fixes the NLP's structure (its terms and rows): a planner builds a new NLP when it changes.
struct Formulation {
  Discretization discretization = Discretization::kCubic;
  // Every knot's actuator inputs (full inverse dynamics) within their limits.
  bool actuator_limits = TaskDefaults::actuator_limits;
  // Every knot's arm collision shapes apart from the body, the ball and the other arm.
  bool self_collision = TaskDefaults::self_collision;
  bool operator==(const Formulation&) const = default;
};

struct PlanningProblem {
  std::string name;
  int intervals = 40;  // N; the horizon has N + 1 knots (a task must give it)
  double dt = 0.1;     // s (a task must give it)
  VectorX q0, qd0, qdd0;
  std::vector<EndEffectorObjective> end_effectors;
  Eigen::Vector2d base_goal = Eigen::Vector2d::Zero();
  Eigen::Vector2d base_weight = Eigen::Vector2d::Zero();
  Vector6 momentum_rate_weight = Vector6::Zero();  // [linear; angular]
  double com_weight = 0.0;
  VectorX joint_acceleration_weight;                           // nq
  double joint_jerk_weight = TaskDefaults::joint_jerk_weight;  // s², every coordinate (JointJerkCost)
  double friction_coefficient = TaskDefaults::friction_coefficient;
  double terminal_weight = TaskDefaults::terminal_weight;  // s: the goal terms' multiplier at the last knot
  std::vector<MassChange> mass_changes;                    // the model is planned with these (a payload, a moved COM)

  HessianMode hessian = HessianMode::kExact;
  Formulation formulation;
  double time_budget = TaskDefaults::time_budget;  // CPU seconds
  int max_iterations = TaskDefaults::max_iterations;
  double tolerance = TaskDefaults::tolerance;
  LinearSolver linear_solver = TaskDefaults::linear_solver;
  bool warm_start = false;
  double warm_start_shift = 0.0;  // s: how far along time the previous solution is advanced
  // Said about the task but not wrong with it (a deprecated field), for the plan's message.
  std::vector<std::string> warnings;

  int knots() const { return intervals + 1; }
};

}  // namespace momentum
