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

}  // namespace momentum
