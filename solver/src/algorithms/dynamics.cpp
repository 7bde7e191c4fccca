#include "momentum/algorithms/dynamics.hpp"

#include "momentum/common/check_argument.hpp"

#include <cmath>

#include "momentum/algorithms/kinematics.hpp"

namespace momentum {
namespace {

void bodyInertias(const Model& model, Data& data) {
  for (int k = 0; k < model.nq(); ++k) {
    const Body& b = model.bodies[static_cast<size_t>(k)];
    const Eigen::Isometry3d& pose = data.body_pose[static_cast<size_t>(k)];
    const Matrix3& rot = pose.linear();
    data.body_inertia[static_cast<size_t>(k)] = spatialInertia(b.mass, pose * b.com, rot * b.inertia * rot.transpose());
  }
}

}  // namespace

double ballSpinInertia(const Model& model) { return model.ball_inertia / (model.ball_radius * model.ball_radius); }

void rnea(const Model& model, Data& data, const Eigen::Ref<const VectorX>& q, const Eigen::Ref<const VectorX>& qd,
          const Eigen::Ref<const VectorX>& qdd) {
  MOMENTUM_CHECK_ARGUMENT_SIZE(q.size(), model.nq(), "q");
  MOMENTUM_CHECK_ARGUMENT_SIZE(qd.size(), model.nq(), "qd");
  MOMENTUM_CHECK_ARGUMENT_SIZE(qdd.size(), model.nq(), "qdd");
  forwardKinematics(model, data, q);
  bodyInertias(model, data);
  // Gravity enters as an upward acceleration of the inertial frame.
  Vector6 a0 = Vector6::Zero();
  a0[2] = model.gravity;
  for (int k = 0; k < model.nq(); ++k) {
    const auto ku = static_cast<size_t>(k);
    const int parent = model.joints[ku].parent;
    const Vector6 vp = parent < 0 ? Vector6::Zero() : data.body_velocity[static_cast<size_t>(parent)];
    const Vector6 ap = parent < 0 ? a0 : data.body_acceleration[static_cast<size_t>(parent)];
    const Vector6& s = data.joint_motion[ku];
    data.body_velocity[ku] = vp + s * qd[k];
    data.body_acceleration[ku] = ap + s * qdd[k] + crossMotion(data.body_velocity[ku], s) * qd[k];
    const Vector6 h = data.body_inertia[ku] * data.body_velocity[ku];
    data.body_force[ku] = data.body_inertia[ku] * data.body_acceleration[ku] + crossForce(data.body_velocity[ku], h);
  }
  for (int k = model.nq() - 1; k >= 0; --k) {
    const auto ku = static_cast<size_t>(k);
    data.tau[k] = data.joint_motion[ku].dot(data.body_force[ku]);
    const int parent = model.joints[ku].parent;
    if (parent >= 0) data.body_force[static_cast<size_t>(parent)] += data.body_force[ku];
  }
  const double spin = ballSpinInertia(model);
  data.tau[kBallX] += spin * qdd[kBallX];
  data.tau[kBallY] += spin * qdd[kBallY];
}

void bodyAccelerationsAndForces(const Model& model, const Data& kinematics, const Eigen::Ref<const VectorX>& qd,
                                const Eigen::Ref<const VectorX>& qdd, const Vector6& base_acceleration,
                                std::vector<Vector6>& acceleration, std::vector<Vector6>& force) {
  for (int b = 0; b < model.nq(); ++b) {
    const auto bu = static_cast<size_t>(b);
    const int parent = model.joints[bu].parent;
    const Vector6& s = kinematics.joint_motion[bu];
    const Vector6& v = kinematics.body_velocity[bu];
    acceleration[bu] = (parent < 0 ? base_acceleration : acceleration[static_cast<size_t>(parent)]) + s * qdd[b] +
                       crossMotion(v, s) * qd[b];
    const Matrix6& inertia = kinematics.body_inertia[bu];
    force[bu] = inertia * acceleration[bu] + crossForce(v, inertia * v);
  }
}

void crba(const Model& model, Data& data, const Eigen::Ref<const VectorX>& q) {
  MOMENTUM_CHECK_ARGUMENT_SIZE(q.size(), model.nq(), "q");
  forwardKinematics(model, data, q);
  bodyInertias(model, data);
  for (int k = model.nq() - 1; k >= 0; --k) {
    const auto ku = static_cast<size_t>(k);
    data.subtree_inertia[ku] = data.body_inertia[ku];
  }
  for (int k = model.nq() - 1; k > 0; --k) {
    const int parent = model.joints[static_cast<size_t>(k)].parent;
    if (parent >= 0) data.subtree_inertia[static_cast<size_t>(parent)] += data.subtree_inertia[static_cast<size_t>(k)];
  }
  data.mass_matrix.setZero();
  for (int k = 0; k < model.nq(); ++k) {
    const auto ku = static_cast<size_t>(k);
    const Vector6 f = data.subtree_inertia[ku] * data.joint_motion[ku];
    for (int j = k; j >= 0; j = model.joints[static_cast<size_t>(j)].parent) {
      const double m = data.joint_motion[static_cast<size_t>(j)].dot(f);
      data.mass_matrix(j, k) = m;
      data.mass_matrix(k, j) = m;
    }
  }
  const double spin = ballSpinInertia(model);
  data.mass_matrix(kBallX, kBallX) += spin;
  data.mass_matrix(kBallY, kBallY) += spin;
}

void gravityVector(const Model& model, Data& data, const Eigen::Ref<const VectorX>& q) {
  rnea(model, data, q, data.zero, data.zero);
}

void actuationMatrix(const Model& model, const Eigen::Ref<const VectorX>& q, Eigen::Ref<MatrixX> s) {
  MOMENTUM_CHECK_ARGUMENT_SIZE(q.size(), model.nq(), "q");
  MOMENTUM_CHECK_ARGUMENT_SIZE(s.rows(), model.nq(), "s's rows");
  MOMENTUM_CHECK_ARGUMENT_SIZE(s.cols(), model.nu(), "s's columns");
  s.setZero();
  const int n = model.nq();
  // Power of the drive: τ_b·(ω_ball - ω_body), with ω_ball·τ_b = f·ṗ.
  s(kBallX, 0) = 1.0;
  s(kBallY, 1) = 1.0;
  const double r = model.ball_radius;
  // τ_b from f: τ_b = r (-f_y, f_x, 0).
  Eigen::Matrix<double, 3, 2> tau_of_f;
  tau_of_f << 0.0, -r, r, 0.0, 0.0, 0.0;
  // Body angular velocity ω = E(φ) φ̇ for R = Rx(φx) Ry(φy) Rz(φz).
  const double cx = std::cos(q[kLeanX]), sx = std::sin(q[kLeanX]);
  const double cy = std::cos(q[kLeanY]), sy = std::sin(q[kLeanY]);
  Matrix3 e;
  e << 1.0, 0.0, sy, 0.0, cx, -sx * cy, 0.0, sx, cx * cy;
  s.block<3, 2>(kLeanX, 0) = -e.transpose() * tau_of_f;
  // The yaw motor and the arm motors drive their own coordinates.
  for (int k = kYaw; k < n; ++k) s(k, Model::inputOf(k)) = 1.0;
}

DriveYawReaction driveYawReaction(const Model& model, const Eigen::Ref<const VectorX>& q) {
  const double r = model.ball_radius;
  const double sx = std::sin(q[kLeanX]), cx = std::cos(q[kLeanX]);
  const double sy = std::sin(q[kLeanY]), cy = std::cos(q[kLeanY]);
  return {r * sx * cy, r * sy, r * cx * cy, -r * sx * sy, r * cy};
}

void actuatorInputs(const Model& model, const Eigen::Ref<const VectorX>& q, const Eigen::Ref<const VectorX>& tau,
                    Eigen::Ref<VectorX> u) {
  MOMENTUM_CHECK_ARGUMENT_SIZE(q.size(), model.nq(), "q");
  MOMENTUM_CHECK_ARGUMENT_SIZE(tau.size(), model.nq(), "tau");
  MOMENTUM_CHECK_ARGUMENT_SIZE(u.size(), model.nu(), "u");
  for (int i = 0; i < model.nu(); ++i) u[i] = tau[Model::coordinateOf(i)];
  const DriveYawReaction s = driveYawReaction(model, q);
  u[2] -= s.x * tau[kBallX] + s.y * tau[kBallY];
}

InverseDynamicsDerivatives::InverseDynamicsDerivatives(const Model& model)
    : q(VectorX::Zero(model.nq())),
      tau(VectorX::Zero(model.nq())),
      dq(MatrixX::Zero(model.nq(), model.nq())),
      dqd(MatrixX::Zero(model.nq(), model.nq())),
      dqdd(MatrixX::Zero(model.nq(), model.nq())),
      scratch(model),
      momentum(static_cast<size_t>(model.nq()), Vector6::Zero()),
      inertia_acceleration(static_cast<size_t>(model.nq()), Vector6::Zero()),
      d_force(static_cast<size_t>(model.nq()), Vector6::Zero()) {}

namespace {

// Column j of dτ from the derivatives of the bodies' own forces in j's subtree (`d_force` holds
// them on entry): summed from the leaves to the root, each joint's τ_k = S_k · F_k changes with F_k
// and, for k in j's subtree, with S_k itself (`motion_moves`).
void sumToTheRoot(const Model& model, const Data& d, int j, bool motion_moves, std::vector<Vector6>& d_force,
                  Eigen::Ref<VectorX> column) {
  const int n = model.nq();
  for (int k = n - 1; k >= 0; --k) {
    const auto ku = static_cast<size_t>(k);
    column[k] = d.joint_motion[ku].dot(d_force[ku]);
    if (motion_moves && model.isAncestorOrSelf(j, k)) {
      column[k] += crossMotion(d.joint_motion[static_cast<size_t>(j)], d.joint_motion[ku]).dot(d.body_force[ku]);
    }
    const int parent = model.joints[ku].parent;
    if (parent >= 0) d_force[static_cast<size_t>(parent)] += d_force[ku];
  }
}

}  // namespace

void computeInverseDynamicsDerivatives(const Model& model, const Eigen::Ref<const VectorX>& q,
                                       const Eigen::Ref<const VectorX>& qd, const Eigen::Ref<const VectorX>& qdd,
                                       InverseDynamicsDerivatives& out) {
  Data& d = out.scratch;
  const int n = model.nq();
  rnea(model, d, q, qd, qdd);  // leaves each body's v, a, I and the subtree forces F in d
  out.q = q;
  out.tau = d.tau;
  for (int l = 0; l < n; ++l) {
    const auto lu = static_cast<size_t>(l);
    out.momentum[lu] = d.body_inertia[lu] * d.body_velocity[lu];
    out.inertia_acceleration[lu] = d.body_inertia[lu] * d.body_acceleration[lu];
  }
  Vector6 gravity = Vector6::Zero();
  gravity[2] = model.gravity;
  for (int j = 0; j < n; ++j) {
    const auto ju = static_cast<size_t>(j);
    const int parent = model.joints[ju].parent;
    const Vector6 v_parent = parent < 0 ? Vector6::Zero() : d.body_velocity[static_cast<size_t>(parent)];
    const Vector6 a_parent = parent < 0 ? gravity : d.body_acceleration[static_cast<size_t>(parent)];
    const Vector6& s = d.joint_motion[ju];
    const Vector6 s_x_vp = crossMotion(s, v_parent);
    const int end = model.subtree_end[ju];

    // Over q_j the subtree [j, end) moves rigidly by the screw S_j: its world-frame motions m change
    // by S_j × (m − m_parent), an inertia by S_j ×* I − I S_j ×, and the velocity-product term of
    // each acceleration also by −(S_j × v_parent) × (v − v_parent). Collected, the force
    // f = I a + v ×* I v changes by S_j ×* I a + I w_a + dv ×* I v + v ×* (S_j ×* I v + I w_v)
    // with w_a = −S_j × a_parent − (S_j × v_parent) × (v − v_parent) and w_v = −S_j × v_parent.
    const Vector6 w_v = -s_x_vp;
    const Vector6 s_x_ap = crossMotion(s, a_parent);
    for (auto& f : out.d_force) f.setZero();
    for (int l = j; l < end; ++l) {
      const auto lu = static_cast<size_t>(l);
      const Matrix6& inertia = d.body_inertia[lu];
      const Vector6& v = d.body_velocity[lu];
      const Vector6 relative = v - v_parent;
      const Vector6 dv = crossMotion(s, relative);
      const Vector6 w_a = -s_x_ap - crossMotion(s_x_vp, relative);
      const Vector6& h = out.momentum[lu];
      out.d_force[lu] = crossForce(s, out.inertia_acceleration[lu]) + inertia * w_a + crossForce(dv, h) +
                        crossForce(v, crossForce(s, h) + inertia * w_v);
    }
    sumToTheRoot(model, d, j, true, out.d_force, out.dq.col(j));

    // Over q̇_j: every velocity in the subtree changes by S_j, every acceleration by
    // S_j × (v − 2 v_parent) (the Coriolis terms of the joints from j down).
    for (auto& f : out.d_force) f.setZero();
    for (int l = j; l < end; ++l) {
      const auto lu = static_cast<size_t>(l);
      const Matrix6& inertia = d.body_inertia[lu];
      const Vector6& v = d.body_velocity[lu];
      out.d_force[lu] =
          inertia * crossMotion(s, v - 2.0 * v_parent) + crossForce(s, out.momentum[lu]) + crossForce(v, inertia * s);
    }
    sumToTheRoot(model, d, j, false, out.d_force, out.dqd.col(j));
  }
  crba(model, d, q);
  out.dqdd = d.mass_matrix;
}

}  // namespace momentum
