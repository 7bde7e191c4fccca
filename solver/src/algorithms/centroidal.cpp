#include "momentum/algorithms/centroidal.hpp"

#include "momentum/algorithms/dynamics.hpp"
#include "momentum/algorithms/kinematics.hpp"
#include "momentum/common/check_argument.hpp"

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
    : dq(Matrix6X::Zero(6, model.nq())),
      dqd(Matrix6X::Zero(6, model.nq())),
      acceleration(static_cast<size_t>(model.nq()), Vector6::Zero()),
      force(static_cast<size_t>(model.nq()), Vector6::Zero()),
      coupling(static_cast<size_t>(model.nq()), Matrix6::Zero()) {}

void computeMomentumRate(const Model& model, const Data& at, const Eigen::Ref<const VectorX>& q,
                         const Eigen::Ref<const VectorX>& qd, const Eigen::Ref<const VectorX>& qdd, MomentumRate& out) {
  MOMENTUM_CHECK_ARGUMENT_SIZE(q.size(), model.nq(), "q");
  MOMENTUM_CHECK_ARGUMENT_SIZE(qd.size(), model.nq(), "qd");
  MOMENTUM_CHECK_ARGUMENT_SIZE(qdd.size(), model.nq(), "qdd");
  const int n = model.nq();
  bodyAccelerationsAndForces(model, at, qd, qdd, Vector6::Zero(), out.acceleration, out.force);
  for (int b = 0; b < n; ++b) {
    const auto bu = static_cast<size_t>(b);
    out.coupling[bu].noalias() = at.body_inertia[bu] * crossMotionMatrix(at.body_velocity[bu]);
  }
  for (int b = n - 1; b > 0; --b) {
    const int parent = model.joints[static_cast<size_t>(b)].parent;
    if (parent < 0) continue;
    out.force[static_cast<size_t>(parent)] += out.force[static_cast<size_t>(b)];
    out.coupling[static_cast<size_t>(parent)] += out.coupling[static_cast<size_t>(b)];
  }
  for (int j = 0; j < n; ++j) {
    const auto ju = static_cast<size_t>(j);
    const int parent = model.joints[ju].parent;
    const Vector6 v_parent = parent < 0 ? Vector6::Zero() : at.body_velocity[static_cast<size_t>(parent)];
    const Vector6 a_parent = parent < 0 ? Vector6::Zero() : out.acceleration[static_cast<size_t>(parent)];
    const Vector6& s = at.joint_motion[ju];
    const Matrix6& composite = at.subtree_inertia[ju];
    const Vector6& h = at.subtree_momentum[ju];
    const Matrix6 y = out.coupling[ju] + out.coupling[ju].transpose();
    const Vector6 u = crossMotion(s, v_parent);
    out.dq.col(j) = crossForce(s, out.force[ju]) - composite * crossMotion(s, a_parent) +
                    composite * crossMotion(u, v_parent) + y * u - crossForce(u, h);
    out.dqd.col(j) = -(y * s) - 2.0 * (composite * u) + crossForce(s, h);
  }
  // From the origin to the COM, and the ball's spin (its inertia times ω_ball(q̈)).
  const Vector6& rate = out.force[0];  // every body hangs below joint 0
  const Vector3 l_rate = rate.head<3>();
  out.value.head<3>() = l_rate;
  out.value.tail<3>() =
      rate.tail<3>() - at.com.cross(l_rate) + model.ball_inertia * ballAngularVelocity(model, qdd[kBallX], qdd[kBallY]);
  const Matrix3 cx = skew(at.com);
  out.dq.bottomRows<3>().noalias() -= cx * out.dq.topRows<3>();
  out.dq.bottomRows<3>().noalias() += skew(l_rate) * at.com_jacobian;
  out.dqd.bottomRows<3>().noalias() -= cx * out.dqd.topRows<3>();
}

}  // namespace momentum
