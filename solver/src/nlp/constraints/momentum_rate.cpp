#include "momentum/nlp/constraints/momentum_rate.hpp"

namespace momentum {

void MomentumRateConstraint::rowScaling(const TypicalMagnitudes& typical, double* scaling) const {
  for (int i = 0; i < 6; ++i) scaling[i] = 1.0 / (i < 3 ? typical.linear_momentum_rate : typical.angular_momentum_rate);
}

void MomentumRateConstraint::calc(const TermContext& c, int k, double* g) const {
  Eigen::Map<Vector6>{g} =
      Eigen::Map<const Vector6>(c.x + c.layout.momentumRate(k)) - c.eval.knot(k).momentum_rate.value;
}

void MomentumRateConstraint::calcDiff(const TermContext& c, int k, EntrySink emit) const {
  const KnotKinematics& kk = c.eval.knot(k);
  const int nq = c.layout.nq(), q = c.layout.q(k), qd = c.layout.qd(k), qdd = c.layout.qdd(k);
  for (int i = 0; i < 6; ++i) {
    emit(i, c.layout.momentumRate(k) + i, 1.0);
    for (int j = 0; j < nq; ++j) emit(i, q + j, -kk.momentum_rate.dq(i, j));
    for (int j = 0; j < nq; ++j) emit(i, qd + j, -kk.momentum_rate.dqd(i, j));
    for (int j = 0; j < nq; ++j) emit(i, qdd + j, -kk.data.centroidal_matrix(i, j));
  }
}

void MomentumRateConstraint::addKinematicGradient(const KnotKinematics& kk, const double* lambda, double* grad) const {
  const int nq = static_cast<int>(kk.data.centroidal_matrix.cols());
  const Eigen::Map<const Vector6> l(lambda);
  Eigen::Map<VectorX>(grad, nq).noalias() -= kk.momentum_rate.dq.transpose() * l;
  Eigen::Map<VectorX>(grad + nq, nq).noalias() -= kk.momentum_rate.dqd.transpose() * l;
  Eigen::Map<VectorX>(grad + 2 * nq, nq).noalias() -= kk.data.centroidal_matrix.transpose() * l;
}

}  // namespace momentum
