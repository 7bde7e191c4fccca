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

// Rolling ball: kinetic energy ½ (I_b / r_b²) |ṗ|², so its generalized inertia is diagonal on (p_x, p_y).
double ballSpinInertia(const Model& model) { return model.ball_inertia / (model.ball_radius * model.ball_radius); }

}  // namespace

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

InverseDynamicsDerivatives::InverseDynamicsDerivatives(const Model& model)
    : tau(VectorX::Zero(model.nq())),
      dq(MatrixX::Zero(model.nq(), model.nq())),
      dqd(MatrixX::Zero(model.nq(), model.nq())),
      dqdd(MatrixX::Zero(model.nq(), model.nq())),
      scratch(model),
      shifted(model.nq()) {}

void computeInverseDynamicsDerivatives(const Model& model, const Eigen::Ref<const VectorX>& q,
                                       const Eigen::Ref<const VectorX>& qd, const Eigen::Ref<const VectorX>& qdd,
                                       InverseDynamicsDerivatives& out) {
  constexpr double kStep = 1e-7;
  Data& d = out.scratch;
  rnea(model, d, q, qd, qdd);
  out.tau = d.tau;
  for (int j = 0; j < model.nq(); ++j) {
    out.shifted = q;
    out.shifted[j] += kStep;
    rnea(model, d, out.shifted, qd, qdd);
    out.dq.col(j) = (d.tau - out.tau) / kStep;
    out.shifted = qd;
    out.shifted[j] += kStep;
    rnea(model, d, q, out.shifted, qdd);
    out.dqd.col(j) = (d.tau - out.tau) / kStep;
  }
  crba(model, d, q);
  out.dqdd = d.mass_matrix;
}

}  // namespace momentum
