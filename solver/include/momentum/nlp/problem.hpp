#pragma once
// A validated planning problem: what the optimizer needs, in the model's units and order.
// Built from a task file by planner/task_validation.hpp; every field is finite and in range.
#include <optional>
#include <string>
#include <vector>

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

struct PlanningProblem {
  std::string name;
  int intervals = 40;  // N; the horizon has N + 1 knots
  double dt = 0.1;
  VectorX q0, qd0, qdd0;
  std::vector<EndEffectorObjective> end_effectors;
  Eigen::Vector2d base_goal = Eigen::Vector2d::Zero();
  Eigen::Vector2d base_weight = Eigen::Vector2d::Zero();
  Vector6 momentum_rate_weight = Vector6::Zero();  // [linear; angular]
  double com_weight = 0.0;
  VectorX joint_acceleration_weight;  // nq
  double friction_coefficient = 0.8;
  double terminal_weight = 1.0;  // multiplier of the goal terms at the last knot

  HessianMode hessian = HessianMode::kExact;
  double time_budget = 10.0;  // CPU seconds
  int max_iterations = 3000;
  double tolerance = 1e-6;
  bool warm_start = false;

  int knots() const { return intervals + 1; }
};

}  // namespace momentum
