#include "momentum/algorithms/weighted_inverse_dynamics.hpp"

#include "momentum/algorithms/centroidal.hpp"
#include "momentum/algorithms/dynamics.hpp"
#include "momentum/common/check_argument.hpp"

namespace momentum {

WeightedInverseDynamics::WeightedInverseDynamics(const Model& model)
    : w(VectorX::Zero(model.nq())),
      tau(VectorX::Zero(model.nq())),
      dq(VectorX::Zero(model.nq())),
      dqd(VectorX::Zero(model.nq())),
      dqdd(VectorX::Zero(model.nq())),
      scratch(model),
      acceleration(static_cast<size_t>(model.nq()), Vector6::Zero()),
      force(static_cast<size_t>(model.nq()), Vector6::Zero()),
      weight_motion(static_cast<size_t>(model.nq()), Vector6::Zero()),
      weighted_inertia(static_cast<size_t>(model.nq()), Vector6::Zero()),
      velocity_product(static_cast<size_t>(model.nq()), Vector6::Zero()),
      weight_coupling(static_cast<size_t>(model.nq()), Matrix6::Zero()) {}

void computeWeightedInverseDynamicsGradient(const Model& model, const Eigen::Ref<const VectorX>& q,
                                            const Eigen::Ref<const VectorX>& qd, const Eigen::Ref<const VectorX>& qdd,
                                            const Eigen::Ref<const VectorX>& w, WeightedInverseDynamics& out) {
  computeCentroidal(model, out.scratch, q, qd);
  computeWeightedInverseDynamicsGradient(model, out.scratch, qd, qdd, w, out);
}

void computeWeightedInverseDynamicsGradient(const Model& model, const Data& d, const Eigen::Ref<const VectorX>& qd,
                                            const Eigen::Ref<const VectorX>& qdd, const Eigen::Ref<const VectorX>& w,
                                            WeightedInverseDynamics& out) {
  MOMENTUM_CHECK_ARGUMENT_SIZE(qd.size(), model.nq(), "qd");
  MOMENTUM_CHECK_ARGUMENT_SIZE(qdd.size(), model.nq(), "qdd");
  MOMENTUM_CHECK_ARGUMENT_SIZE(w.size(), model.nq(), "w");
  const int n = model.nq();
  Vector6 gravity = Vector6::Zero();
  gravity[2] = model.gravity;
  out.w = w;
  // rnea's passes over the given kinematics: τ_j = S_j · F_j.
  bodyAccelerationsAndForces(model, d, qd, qdd, gravity, out.acceleration, out.force);
  for (int b = n - 1; b >= 0; --b) {
    const auto bu = static_cast<size_t>(b);
    out.tau[b] = d.joint_motion[bu].dot(out.force[bu]);
    const int parent = model.joints[bu].parent;
    if (parent >= 0) out.force[static_cast<size_t>(parent)] += out.force[bu];
  }
  const double spin = ballSpinInertia(model);
  out.tau[kBallX] += spin * qdd[kBallX];
  out.tau[kBallY] += spin * qdd[kBallY];
  for (int b = 0; b < n; ++b) {
    const auto bu = static_cast<size_t>(b);
    const int parent = model.joints[bu].parent;
    const Vector6& s = d.joint_motion[bu];
    out.weight_motion[bu] = (parent < 0 ? Vector6::Zero() : out.weight_motion[static_cast<size_t>(parent)]) + s * w[b];
    const Matrix6& inertia = d.body_inertia[bu];
    const Vector6& v = d.body_velocity[bu];
    const Vector6& wb = out.weight_motion[bu];
    const Vector6 iw = inertia * wb;
    out.weighted_inertia[bu] = iw;
    out.velocity_product[bu] = crossForce(v, iw) - crossForce(wb, inertia * v) - inertia * crossMotion(v, wb);
  }
  for (int b = n - 1; b > 0; --b) {
    const int parent = model.joints[static_cast<size_t>(b)].parent;
    if (parent < 0) continue;
    out.weighted_inertia[static_cast<size_t>(parent)] += out.weighted_inertia[static_cast<size_t>(b)];
    out.velocity_product[static_cast<size_t>(parent)] += out.velocity_product[static_cast<size_t>(b)];
  }
  for (int j = 0; j < n; ++j) {
    const auto ju = static_cast<size_t>(j);
    const int parent = model.joints[ju].parent;
    const auto pu = static_cast<size_t>(parent);
    const Vector6 v_parent = parent < 0 ? Vector6::Zero() : d.body_velocity[pu];
    const Vector6 a_parent = parent < 0 ? gravity : out.acceleration[pu];
    const Vector6 w_parent = parent < 0 ? Vector6::Zero() : out.weight_motion[pu];
    const Vector6& s = d.joint_motion[ju];
    const Vector6& p = out.weighted_inertia[ju];
    const Vector6& x = out.velocity_product[ju];
    const Vector6 s_x_vp = crossMotion(s, v_parent);
    out.dq[j] = -crossMotion(s, w_parent).dot(out.force[ju]) - crossMotion(s, a_parent).dot(p) +
                crossMotion(s_x_vp, v_parent).dot(p) - s_x_vp.dot(x);
    out.dqd[j] = s.dot(x) - 2.0 * s_x_vp.dot(p);
    out.dqdd[j] = s.dot(p);
  }
  out.dqdd[kBallX] += spin * w[kBallX];
  out.dqdd[kBallY] += spin * w[kBallY];
}

void computeWeightedInverseDynamicsVelocityHessian(const Model& model, const Data& d, WeightedInverseDynamics& at,
                                                   Eigen::Ref<MatrixX> hessian) {
  MOMENTUM_CHECK_ARGUMENT_SIZE(hessian.rows(), model.nq(), "hessian's rows");
  MOMENTUM_CHECK_ARGUMENT_SIZE(hessian.cols(), model.nq(), "hessian's columns");
  const int n = model.nq();
  for (int b = 0; b < n; ++b) {
    const auto bu = static_cast<size_t>(b);
    at.weight_coupling[bu].noalias() = d.body_inertia[bu] * crossMotionMatrix(at.weight_motion[bu]);
  }
  for (int b = n - 1; b > 0; --b) {
    const int parent = model.joints[static_cast<size_t>(b)].parent;
    if (parent >= 0) at.weight_coupling[static_cast<size_t>(parent)] += at.weight_coupling[static_cast<size_t>(b)];
  }
  hessian.setZero();
  for (int i = 0; i < n; ++i) {
    const auto iu = static_cast<size_t>(i);
    const Vector6& si = d.joint_motion[iu];
    const Matrix6& coupling = at.weight_coupling[iu];
    const Vector6 g_si = coupling * si + coupling.transpose() * si;  // (N_i + N_iᵀ) S_i
    for (int k = i; k >= 0; k = model.joints[static_cast<size_t>(k)].parent) {
      const Vector6& sk = d.joint_motion[static_cast<size_t>(k)];
      const double h = -crossMotion(si, sk).dot(at.weighted_inertia[iu]) + g_si.dot(sk);
      hessian(i, k) = h;
      hessian(k, i) = h;
    }
  }
}

}  // namespace momentum
