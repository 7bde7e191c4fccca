#include "momentum/algorithms/centroidal.hpp"

#include "momentum/algorithms/kinematics.hpp"

namespace momentum {
namespace {

// Body inertias in {I}, subtree inertias and subtree momenta about the origin.
void accumulateSubtrees(const Model& model, Data& data) {
  for (int k = 0; k < model.nq(); ++k) {
    const Body& b = model.bodies[static_cast<size_t>(k)];
    const Eigen::Isometry3d& pose = data.body_pose[static_cast<size_t>(k)];
    const Matrix3& rot = pose.linear();
    data.body_inertia[static_cast<size_t>(k)] = spatialInertia(b.mass, pose * b.com, rot * b.inertia * rot.transpose());
  }
  for (int k = model.nq() - 1; k >= 0; --k) {
    const auto ku = static_cast<size_t>(k);
    data.subtree_momentum[ku] = data.body_inertia[ku] * data.body_velocity[ku];
    data.subtree_inertia[ku] = data.body_inertia[ku];
  }
  for (int k = model.nq() - 1; k > 0; --k) {
    const auto ku = static_cast<size_t>(k);
    const int parent = model.joints[ku].parent;
    if (parent < 0) continue;
    data.subtree_inertia[static_cast<size_t>(parent)] += data.subtree_inertia[ku];
    data.subtree_momentum[static_cast<size_t>(parent)] += data.subtree_momentum[ku];
  }
}

}  // namespace

void computeCentroidal(const Model& model, Data& data, const Eigen::Ref<const VectorX>& q,
                       const Eigen::Ref<const VectorX>& qd) {
  forwardKinematics(model, data, q);
  forwardVelocities(model, data, qd);
  accumulateSubtrees(model, data);

  // Every body hangs below joint 0 (ball x), so its subtree is the whole robot.
  const Matrix6& total = data.subtree_inertia[0];
  data.mass = total(0, 0);
  data.com = Vector3(total(5, 1), total(3, 2), total(4, 0)) / data.mass;  // from the m [c]x block
  const Vector6& h_origin = data.subtree_momentum[0];

  for (int k = 0; k < model.nq(); ++k) {
    data.centroidal_matrix.col(k) =
        data.subtree_inertia[static_cast<size_t>(k)] * data.joint_motion[static_cast<size_t>(k)];
  }
  data.com_jacobian = data.centroidal_matrix.topRows<3>() / data.mass;
  // Shift the angular rows from the origin to the COM: k_G = k_O - r x l.
  const Matrix3 rx = skew(data.com);
  data.centroidal_matrix.bottomRows<3>().noalias() -= rx * data.centroidal_matrix.topRows<3>();
  const double spin = model.ball_inertia / model.ball_radius;
  data.centroidal_matrix(3, kBallY) -= spin;
  data.centroidal_matrix(4, kBallX) += spin;

  data.momentum.head<3>() = h_origin.head<3>();
  data.momentum.tail<3>() = h_origin.tail<3>() - data.com.cross(h_origin.head<3>()) +
                            model.ball_inertia * ballAngularVelocity(model, qd[kBallX], qd[kBallY]);
}

void computeCentroidalDerivatives(const Model& model, Data& data, const Eigen::Ref<const VectorX>& q,
                                  const Eigen::Ref<const VectorX>& qd) {
  computeCentroidal(model, data, q, qd);
  // About the origin, d H / d q_k = S_k x* H_sub(k) - I_sub(k) (S_k x V_k): moving joint k turns
  // its whole subtree, rotating both that subtree's momentum and its inertia.
  for (int k = 0; k < model.nq(); ++k) {
    const auto ku = static_cast<size_t>(k);
    const Vector6& s = data.joint_motion[ku];
    data.momentum_dq.col(k) =
        crossForce(s, data.subtree_momentum[ku]) - data.subtree_inertia[ku] * crossMotion(s, data.body_velocity[ku]);
  }
  // k_G = k_O - r x l  ⇒  d k_G = d k_O - r x d l + l x d r.
  const Vector3 l = data.momentum.head<3>();
  data.momentum_dq.bottomRows<3>().noalias() -= skew(data.com) * data.momentum_dq.topRows<3>();
  data.momentum_dq.bottomRows<3>().noalias() += skew(l) * data.com_jacobian;
  data.centroidal_bias.noalias() = data.momentum_dq * qd;
}

MomentumRate::MomentumRate(const Model& model)
    : dq(Matrix6X::Zero(6, model.nq())), dqd(Matrix6X::Zero(6, model.nq())), scratch(model), q_shifted(model.nq()) {}

void computeMomentumRate(const Model& model, const Data& at, const Eigen::Ref<const VectorX>& q,
                         const Eigen::Ref<const VectorX>& qd, const Eigen::Ref<const VectorX>& qdd, MomentumRate& out) {
  out.value.noalias() = at.centroidal_matrix * qdd;
  out.value += at.centroidal_bias;
  // A(q) q̈ is A(q) v at v = q̈: its q-Jacobian is d(A v)/dq there.
  computeCentroidalDerivatives(model, out.scratch, q, qdd);
  out.dq = out.scratch.momentum_dq;
  // Ȧ q̇ = Σ_j ∂(A q̇)/∂q_j q̇_j = d/dε [A(q + ε q̇) q̇] is quadratic in q̇: its q̇-Jacobian is
  // d(A q̇)/dq + Ȧ, and its q-Jacobian the derivative of d(A q̇)/dq along q̇. Both derivatives along
  // q̇ are central differences over one direction (two evaluations, not 2 nq): a step of 1e-4 rad
  // along it keeps truncation near 1e-9 and rounding near 1e-12, relative.
  out.dqd = at.momentum_dq;
  const double speed = qd.norm();
  if (speed == 0.0) return;  // Ȧ q̇ and both of its Jacobians vanish at rest
  constexpr double kStep = 1e-4;
  const double eps = kStep / speed;
  for (const double sign : {1.0, -1.0}) {
    out.q_shifted = q + (sign * eps) * qd;
    computeCentroidalDerivatives(model, out.scratch, out.q_shifted, qd);
    out.dq += (sign / (2.0 * eps)) * out.scratch.momentum_dq;
    out.dqd += (sign / (2.0 * eps)) * out.scratch.centroidal_matrix;
  }
}

}  // namespace momentum
