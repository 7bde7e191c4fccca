#pragma once
// Centre of mass and centroidal momentum (paper eq. 4-5) with their first derivatives.
// The momentum is [linear l; angular k about the COM], both in {I}; it includes the rolling ball's
// spin ω_ball = (-ṗ_y / r_b, ṗ_x / r_b, 0), which the kinematic tree does not carry.
#include "momentum/model/data.hpp"

namespace momentum {

// data.mass, data.com, data.com_jacobian, data.momentum and data.centroidal_matrix A(q).
// Runs forward kinematics and velocities itself.
void computeCentroidal(const Model& model, Data& data, const Eigen::Ref<const VectorX>& q,
                       const Eigen::Ref<const VectorX>& qd);

// computeCentroidal plus data.momentum_dq = d(A(q) q̇)/dq and data.centroidal_bias = Ȧ(q, q̇) q̇.
// (d(A(q) q̇)/dq̇ is data.centroidal_matrix.)
void computeCentroidalDerivatives(const Model& model, Data& data, const Eigen::Ref<const VectorX>& q,
                                  const Eigen::Ref<const VectorX>& qd);

// The full model's centroidal momentum rate ḣ = A(q) q̈ + Ȧ(q, q̇) q̇ (N; N m about the COM) and its
// Jacobians over q and q̇; over q̈ it is A(q). `at` holds computeCentroidalDerivatives at (q, q̇).
struct MomentumRate {
  explicit MomentumRate(const Model& model);
  Vector6 value = Vector6::Zero();
  Matrix6X dq, dqd;
  Data scratch;       // the evaluations at (q, q̈) and q ± ε q̇
  VectorX q_shifted;  // q ± ε q̇
};
void computeMomentumRate(const Model& model, const Data& at, const Eigen::Ref<const VectorX>& q,
                         const Eigen::Ref<const VectorX>& qd, const Eigen::Ref<const VectorX>& qdd, MomentumRate& out);

// Angular velocity of the rolling ball in {I} for ball velocity (ṗ_x, ṗ_y).
inline Vector3 ballAngularVelocity(const Model& model, double pxd, double pyd) {
  return Vector3(-pyd / model.ball_radius, pxd / model.ball_radius, 0.0);
}

}  // namespace momentum
