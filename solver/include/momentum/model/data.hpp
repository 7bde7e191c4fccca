#pragma once
// Per-thread workspace of the algorithms: sized once from a Model, so that no algorithm
// allocates. Quantities are in the inertial frame unless noted.
#include <vector>

#include "momentum/model/model.hpp"

namespace momentum {

struct Data {
  explicit Data(const Model& model);

  // Kinematics.
  std::vector<Eigen::Isometry3d> body_pose;   // body frame in the inertial frame
  std::vector<Eigen::Isometry3d> frame_pose;  // named frames in the inertial frame
  std::vector<Vector6> joint_motion;          // S_k: motion of body k per unit q̇_k
  std::vector<Vector6> body_velocity;         // V_k

  // Inertias and momenta about the inertial origin.
  std::vector<Matrix6> body_inertia;      // I_k
  std::vector<Matrix6> subtree_inertia;   // composite inertia of the subtree of k
  std::vector<Vector6> subtree_momentum;  // momentum of the subtree of k

  // Centroidal quantities: momentum about the COM as [linear; angular].
  double mass = 0.0;
  Vector3 com = Vector3::Zero();
  Matrix3X com_jacobian;  // d com / d q
  Vector6 momentum = Vector6::Zero();
  Matrix6X centroidal_matrix;                 // A(q), momentum = A q̇
  Matrix6X momentum_dq;                       // d(A(q) q̇)/dq
  Vector6 centroidal_bias = Vector6::Zero();  // Ȧ(q, q̇) q̇

  // Dynamics.
  std::vector<Vector6> body_acceleration;
  std::vector<Vector6> body_force;
  VectorX tau;   // generalized forces from rnea
  VectorX zero;  // nq zeros, so that gravityVector needs no temporary
  MatrixX mass_matrix;
};

}  // namespace momentum
