#pragma once
// The gradient of one weighted sum of the inverse dynamics, L = wᵀ τ(q, q̇, q̈) with w held fixed,
// and its (q̇, q̇) curvature, in O(n) and O(n · depth): what a constraint's multipliers need from
// the full model, without the n × n Jacobians of computeInverseDynamicsDerivatives (which costs
// 2 n subtree sweeps). The exact Hessian differences this gradient along q.
//
// Derivation (inertial frame, as dynamics.cpp): with w_b = Σ_{i ∈ anc(b)} S_i w_i, the body motion
// the weights would give as joint rates, L = Σ_b w_bᵀ f_b. Over q_j the subtree of j turns rigidly
// about S_j, which leaves every pairing w_bᵀ f_b unchanged; only what does not turn with it moves
// L: the weight motion, the velocity and the acceleration of j's parent (gravity for a root). With
// the subtree sums F_j = Σ f_b, P_j = Σ I_b w_b and
// X_j = Σ (v_b ×* I_b w_b − w_b ×* I_b v_b − I_b (v_b × w_b)):
//   ∂L/∂q_j  = −(S_j × w_p)ᵀ F_j − (S_j × a_p)ᵀ P_j + ((S_j × v_p) × v_p)ᵀ P_j − (S_j × v_p)ᵀ X_j
//   ∂L/∂q̇_j = S_jᵀ X_j − 2 (S_j × v_p)ᵀ P_j
//   ∂L/∂q̈_j = S_jᵀ P_j (+ the ball's spin inertia times w_j on the ball coordinates)
// and, L being quadratic in q̇, for k an ancestor of i or i itself, with N_i = Σ I_b (w_b ×):
//   ∂²L/∂q̇_i∂q̇_k = −(S_i × S_k)ᵀ P_i + S_iᵀ (N_i + N_iᵀ) S_k, zero for unrelated i and k.
#include <vector>

#include "momentum/model/data.hpp"

namespace momentum {

struct WeightedInverseDynamics {
  explicit WeightedInverseDynamics(const Model& model);
  VectorX w;                              // the weights it was evaluated with
  VectorX tau;                            // τ(q, q̇, q̈)
  VectorX dq, dqd, dqdd;                  // ∇ of wᵀ τ over q, q̇, q̈
  Data scratch;                           // the kinematics, for the overload that computes them
  std::vector<Vector6> acceleration;      // a_b, gravity as the base's upward acceleration
  std::vector<Vector6> force;             // f_b, then per subtree F_j
  std::vector<Vector6> weight_motion;     // w_b
  std::vector<Vector6> weighted_inertia;  // P_j, then per subtree
  std::vector<Vector6> velocity_product;  // X_j, per subtree
  std::vector<Matrix6> weight_coupling;   // N_j, per subtree (the velocity Hessian's)
};

// τ and the gradient of wᵀ τ at (q, q̇, q̈), from `kinematics`: the body poses, joint motions, body
// velocities and inertias at (q, q̇), as computeCentroidal leaves them.
void computeWeightedInverseDynamicsGradient(const Model& model, const Data& kinematics,
                                            const Eigen::Ref<const VectorX>& qd, const Eigen::Ref<const VectorX>& qdd,
                                            const Eigen::Ref<const VectorX>& w, WeightedInverseDynamics& out);
// The same, computing the kinematics at q into out.scratch first.
void computeWeightedInverseDynamicsGradient(const Model& model, const Eigen::Ref<const VectorX>& q,
                                            const Eigen::Ref<const VectorX>& qd, const Eigen::Ref<const VectorX>& qdd,
                                            const Eigen::Ref<const VectorX>& w, WeightedInverseDynamics& out);

// ∂²(wᵀ τ)/∂q̇² (symmetric, nq × nq) at the q and w of the last gradient call on `at`, with the
// same `kinematics` (out.scratch after the second overload), into hessian. It does not depend on
// q̇ or q̈.
void computeWeightedInverseDynamicsVelocityHessian(const Model& model, const Data& kinematics,
                                                   WeightedInverseDynamics& at, Eigen::Ref<MatrixX> hessian);

}  // namespace momentum
