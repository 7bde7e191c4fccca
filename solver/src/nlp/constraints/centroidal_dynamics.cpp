#include "momentum/nlp/constraints/centroidal_dynamics.hpp"

namespace momentum {
namespace {

// c − r: the contact point under the ball centre, from the COM.
Vector3 leverArm(const TermContext& c, int k) {
  const double* x = c.x;
  const int q = c.layout.q(k), r = c.layout.com(k);
  return Vector3(x[q + kBallX], x[q + kBallY], 0.0) - Vector3(x[r], x[r + 1], x[r + 2]);
}

}  // namespace

void CentroidalDynamicsConstraint::rowScaling(const TypicalMagnitudes& typical, double* scaling) const {
  // Linear rows in N; angular rows in N m, the force at lever arms of about 1 m.
  for (int i = 0; i < 6; ++i) scaling[i] = 1.0 / typical.force;
}

void CentroidalDynamicsConstraint::calc(const TermContext& c, int k, double* g) const {
  const Eigen::Map<const Vector3> force(c.x + c.layout.force(k));
  const Eigen::Map<const Vector6> hd(c.x + c.layout.momentumRate(k));
  const double tz = c.x[c.layout.torqueZ(k)];
  Eigen::Map<Vector3>{g} = hd.head<3>() - force - mass_ * gravity_;
  Eigen::Map<Vector3>(g + 3) = hd.tail<3>() - leverArm(c, k).cross(force) - Vector3(0, 0, tz);
}

void CentroidalDynamicsConstraint::calcDiff(const TermContext& c, int k, EntrySink emit) const {
  const int q = c.layout.q(k), r = c.layout.com(k), f = c.layout.force(k), hd = c.layout.momentumRate(k);
  const Matrix3 fx = skew(Eigen::Map<const Vector3>(c.x + f)), dx = skew(leverArm(c, k));
  for (int i = 0; i < 3; ++i) {
    emit(i, hd + i, 1.0);
    emit(i, f + i, -1.0);
  }
  // −(c − r) × F = F × (c − r): ∂/∂c = [F]×, ∂/∂r = −[F]×, ∂/∂F = −[c − r]×.
  for (int i = 0; i < 3; ++i) {
    emit(3 + i, hd + 3 + i, 1.0);
    emit(3 + i, q + kBallX, fx(i, 0));
    emit(3 + i, q + kBallY, fx(i, 1));
    for (int j = 0; j < 3; ++j) emit(3 + i, r + j, -fx(i, j));
    for (int j = 0; j < 3; ++j) emit(3 + i, f + j, -dx(i, j));
    if (i == 2) emit(3 + i, c.layout.torqueZ(k), -1.0);
  }
}

void CentroidalDynamicsConstraint::addHessian(const TermContext& c, int k, const double* lambda, EntrySink add) const {
  // −λᵀ (d × F) with d = c − r couples d and F: −∂²(λᵀ [d]× F)/∂d∂F = [λ]× (rows d, columns F).
  const Matrix3 lx = skew(Vector3(lambda[3], lambda[4], lambda[5]));
  const int f = c.layout.force(k), r = c.layout.com(k), q = c.layout.q(k);
  for (int j = 0; j < 3; ++j) {
    add(f + j, q + kBallX, lx(0, j));
    add(f + j, q + kBallY, lx(1, j));
    for (int i = 0; i < 3; ++i) add(f + j, r + i, -lx(i, j));
  }
}

}  // namespace momentum
