#include "momentum/controller/gain_design.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <stdexcept>

#include "momentum/algorithms/dynamics.hpp"
#include "momentum/model/data.hpp"

namespace momentum::controller {

namespace {

using Matrix4 = Eigen::Matrix4d;
using Vector4 = Eigen::Vector4d;

// exp([A B; 0 0] dt) by its series: the zero-order-hold discretization.
void discretize(const Matrix4& a, const Vector4& b, double dt, Matrix4& ad, Vector4& bd) {
  Eigen::Matrix<double, 5, 5> m = Eigen::Matrix<double, 5, 5>::Zero();
  m.topLeftCorner<4, 4>() = a * dt;
  m.topRightCorner<4, 1>() = b * dt;
  Eigen::Matrix<double, 5, 5> term = Eigen::Matrix<double, 5, 5>::Identity(), sum = term;
  for (int k = 1; k < 20; ++k) {
    term = term * m / k;
    sum += term;
  }
  ad = sum.topLeftCorner<4, 4>();
  bd = sum.topRightCorner<4, 1>();
}

Eigen::RowVector4d lqr(const Matrix4& ad, const Vector4& bd, const Matrix4& q, double r) {
  Matrix4 p = q;
  for (int i = 0; i < 200000; ++i) {
    const double s = r + bd.dot(p * bd);
    const Eigen::RowVector4d k = (bd.transpose() * p * ad) / s;
    const Matrix4 next = q + ad.transpose() * p * ad - ad.transpose() * p * bd * k;
    if ((next - p).cwiseAbs().maxCoeff() < 1e-10 * (1.0 + p.cwiseAbs().maxCoeff())) {
      p = next;
      break;
    }
    p = next;
  }
  return (bd.transpose() * p * ad) / (r + bd.dot(p * bd));
}

}  // namespace

BalanceGains designBalanceGains(const Model& model, double rate, const LqrWeights& w) {
  if (!(rate > 0.0)) throw std::invalid_argument("the control rate must be > 0");
  Data data(model);
  const VectorX& q0 = model.neutral_pose;
  crba(model, data, q0);
  const MatrixX mass = data.mass_matrix;
  // Gravity stiffness dG/dq by central differences.
  const int n = model.nq();
  MatrixX stiffness(n, n);
  const double h = 1e-6;
  for (int j = 0; j < n; ++j) {
    VectorX qp = q0, qm = q0;
    qp[j] += h;
    qm[j] -= h;
    gravityVector(model, data, qp);
    const VectorX gp = data.tau;
    gravityVector(model, data, qm);
    stiffness.col(j) = (gp - data.tau) / (2 * h);
  }
  MatrixX s(n, model.nu());
  actuationMatrix(model, q0, s);

  BalanceGains gains;
  const struct {
    int ball, lean, input;
    AxisGains* out;
  } axes[2] = {{kBallX, kLeanY, 0, gains.mutable_x()}, {kBallY, kLeanX, 1, gains.mutable_y()}};
  for (const auto& axis : axes) {
    const int idx[2] = {axis.ball, axis.lean};
    Eigen::Matrix2d m2, k2;
    Eigen::Vector2d b2;
    for (int i = 0; i < 2; ++i) {
      b2[i] = s(idx[i], axis.input);
      for (int j = 0; j < 2; ++j) {
        m2(i, j) = mass(idx[i], idx[j]);
        k2(i, j) = stiffness(idx[i], idx[j]);
      }
    }
    // M δq̈ + K δq = B u  →  ż = A z + B u with z = [x, θ, ẋ, θ̇].
    Matrix4 a = Matrix4::Zero();
    a.topRightCorner<2, 2>().setIdentity();
    a.bottomLeftCorner<2, 2>() = -m2.inverse() * k2;
    Vector4 b = Vector4::Zero();
    b.tail<2>() = m2.inverse() * b2;
    Matrix4 ad;
    Vector4 bd;
    discretize(a, b, 1.0 / rate, ad, bd);
    const Matrix4 q = Vector4(w.position, w.lean, w.velocity, w.lean_rate).asDiagonal();
    const Eigen::RowVector4d k = lqr(ad, bd, q, w.input);
    axis.out->set_inner_kp(k[1]);
    axis.out->set_inner_kd(k[3]);
    axis.out->set_inner_ki(w.integral_ratio * k[1]);
    axis.out->set_outer_kp(k[0] / k[1]);
    axis.out->set_outer_kd(k[2] / k[1]);
  }
  return gains;
}

ArmGains designArmGains(const Model& model, double bandwidth, double damping) {
  Data data(model);
  crba(model, data, model.neutral_pose);
  const VectorX free_inertia = data.mass_matrix.inverse().diagonal().cwiseInverse();
  const int arms = model.nq() - kBaseDofs;
  const int per_arm = arms / 2;
  ArmGains gains;
  for (int i = 0; i < per_arm; ++i) {
    const double m = std::min(free_inertia[kBaseDofs + i], free_inertia[kBaseDofs + per_arm + i]);
    gains.add_kp(bandwidth * bandwidth * m);
    gains.add_kd(2.0 * damping * bandwidth * m);
  }
  gains.set_feed_forward(true);
  return gains;
}

}  // namespace momentum::controller
