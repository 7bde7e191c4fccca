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
// Jacobians over q and q̇; over q̈ it is A(q). `at` holds computeCentroidalDerivatives at (q, q̇),
// whose kinematics, inertias and subtree momenta it reuses.
//
// About the origin the rate is the sum of the bodies' forces without gravity, F_0 = Σ (I_b a_b +
// v_b ×* I_b v_b): the root's subtree force of rnea with a zero base acceleration. Its derivatives
// follow dynamics.cpp's rule (over q_j the subtree of j turns rigidly about S_j, and only its
// parent's motion does not), collected per subtree with the composite inertia I_j, the subtree
// momentum H_j, the subtree force F_j and Y_j = Σ I_b (v_b ×), u = S_j × v_parent:
//   ∂F_0/∂q_j = S_j ×* F_j − I_j (S_j × a_parent) + I_j (u × v_parent) + (Y_j + Y_jᵀ) u − u ×* H_j
//   ∂F_0/∂q̇_j = −(Y_j + Y_jᵀ) S_j − 2 I_j u + S_j ×* H_j
// and the shift to the COM, k̇_G = k̇_O − c × l̇ (ċ × l = 0), adds −c × ∂l̇ + l̇ × ∂c.
struct MomentumRate {
  explicit MomentumRate(const Model& model);
  Vector6 value = Vector6::Zero();
  Matrix6X dq, dqd;
  std::vector<Vector6> acceleration;  // a_b, without gravity
  std::vector<Vector6> force;         // f_b, then per subtree F_j
  std::vector<Matrix6> coupling;      // I_b (v_b ×), then per subtree Y_j
};
void computeMomentumRate(const Model& model, const Data& at, const Eigen::Ref<const VectorX>& q,
                         const Eigen::Ref<const VectorX>& qd, const Eigen::Ref<const VectorX>& qdd, MomentumRate& out);

// Angular velocity of the rolling ball in {I} for ball velocity (ṗ_x, ṗ_y).
inline Vector3 ballAngularVelocity(const Model& model, double pxd, double pyd) {
  return Vector3(-pyd / model.ball_radius, pxd / model.ball_radius, 0.0);
}

}  // namespace momentum
