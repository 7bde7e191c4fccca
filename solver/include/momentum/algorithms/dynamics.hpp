#pragma once
// Full rigid-body dynamics of the 19-DOF model, M(q) q̈ + C(q, q̇) q̇ + G(q) = S(q) u + contact,
// with the rolling ball's spin inertia included. Used to check plans (actuator torques) and by
// the controller; the planner itself uses the centroidal model.
#include <vector>

#include "momentum/model/data.hpp"

namespace momentum {

// Inverse dynamics (recursive Newton-Euler): data.tau = M q̈ + C q̇ + G. The ground contact is the
// rolling constraint on (p_x, p_y) itself, so no separate contact force appears here.
void rnea(const Model& model, Data& data, const Eigen::Ref<const VectorX>& q, const Eigen::Ref<const VectorX>& qd,
          const Eigen::Ref<const VectorX>& qdd);

// The rolling ball's spin: kinetic energy ½ (I_b / r_b²) |ṗ|², so its generalized inertia is
// I_b / r_b² on each of (p_x, p_y), added to M there.
double ballSpinInertia(const Model& model);

// rnea's forward pass over kinematics already evaluated (`kinematics`: joint motions, body
// velocities and inertias, as computeCentroidal leaves them): each body's acceleration, with
// `base_acceleration` as the root's parent's (gravity upward for the inverse dynamics, zero for
// the momentum rate), and its force I a + v ×* I v, into acceleration and force (nq each).
void bodyAccelerationsAndForces(const Model& model, const Data& kinematics, const Eigen::Ref<const VectorX>& qd,
                                const Eigen::Ref<const VectorX>& qdd, const Vector6& base_acceleration,
                                std::vector<Vector6>& acceleration, std::vector<Vector6>& force);

// Joint-space mass matrix (composite rigid body algorithm) into data.mass_matrix.
void crba(const Model& model, Data& data, const Eigen::Ref<const VectorX>& q);

// Gravity vector G(q) into data.tau.
void gravityVector(const Model& model, Data& data, const Eigen::Ref<const VectorX>& q);

// Generalized forces of the nu = nq - 2 actuator inputs u = [f_x, f_y, τ_yaw, arm torques...]:
// Q = S(q) u. The ball drive applies torque τ_b to the ball and -τ_b to the body; f = (τ_b,y, -τ_b,x) / r_b
// is the equivalent force at the contact, so f acts on (p_x, p_y) and its reaction on the lean and
// yaw angles through the body's angular-velocity Jacobian. The yaw motor acts on the yaw angle.
void actuationMatrix(const Model& model, const Eigen::Ref<const VectorX>& q, Eigen::Ref<MatrixX> s);

// The ball drive's reaction on the yaw coordinate per unit of its force f: S(q)'s (yaw, f_x) and
// (yaw, f_y) entries, r (sin φx cos φy, sin φy), and their derivatives over the lean angles.
struct DriveYawReaction {
  double x, y;                  // S(yaw, f_x), S(yaw, f_y)
  double x_dlean_x, x_dlean_y;  // ∂S(yaw, f_x)/∂φ_x, ∂/∂φ_y
  double y_dlean_y;             // ∂S(yaw, f_y)/∂φ_y (it does not depend on φ_x)
};
DriveYawReaction driveYawReaction(const Model& model, const Eigen::Ref<const VectorX>& q);

// The actuator inputs u that produce the generalized forces τ on the actuated coordinates (the ball,
// yaw and the arms; S(q)'s rows there are triangular): f = τ_ball, the yaw torque τ_yaw less the
// drive's reaction on yaw, the arm torques τ_arm. The lean rows are left to the dynamics.
void actuatorInputs(const Model& model, const Eigen::Ref<const VectorX>& q, const Eigen::Ref<const VectorX>& tau,
                    Eigen::Ref<VectorX> u);

// Inverse dynamics τ = M q̈ + C q̇ + G with its Jacobians, analytic (after Carpentier & Mansard,
// "Analytical derivatives of rigid body dynamics algorithms", RSS 2018, in the inertial frame): one
// rnea pass, then per coordinate j the change of every body force in j's subtree as that subtree
// turns about (or slides along) S_j, summed back to the root; over q̈ it is M(q) (crba).
struct InverseDynamicsDerivatives {
  explicit InverseDynamicsDerivatives(const Model& model);
  VectorX q;  // where they were evaluated
  VectorX tau;
  MatrixX dq, dqd, dqdd;
  Data scratch;
  std::vector<Vector6> momentum;              // I_k v_k
  std::vector<Vector6> inertia_acceleration;  // I_k a_k
  std::vector<Vector6> d_force;               // the subtree force's derivative along one coordinate
};
void computeInverseDynamicsDerivatives(const Model& model, const Eigen::Ref<const VectorX>& q,
                                       const Eigen::Ref<const VectorX>& qd, const Eigen::Ref<const VectorX>& qdd,
                                       InverseDynamicsDerivatives& out);

}  // namespace momentum
