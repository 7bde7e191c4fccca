#include "momentum/nlp/constraints/momentum.hpp"

namespace momentum {

void MomentumConstraint::rowScaling(const TypicalMagnitudes& typical, double* scaling) const {
  for (int i = 0; i < rows(); ++i) {
    scaling[i] = 1.0 / (first_ + i < 3 ? typical.linear_momentum : typical.angular_momentum);
  }
}

void MomentumConstraint::calc(const TermContext& c, int k, double* g) const {
  const Vector6& model_h = c.eval.knot(k).data.momentum;
  const double* h = c.x + c.layout.momentum(k);
  for (int i = 0; i < rows(); ++i) g[i] = h[first_ + i] - model_h[first_ + i];
}

void MomentumConstraint::calcDiff(const TermContext& c, int k, EntrySink emit) const {
  const Data& d = c.eval.knot(k).data;
  const int nq = c.layout.nq(), q = c.layout.q(k), qd = c.layout.qd(k);
  for (int i = 0; i < rows(); ++i) {
    const int row = first_ + i;
    emit(i, c.layout.momentum(k) + row, 1.0);
    for (int j = 0; j < nq; ++j) emit(i, q + j, -d.momentum_dq(row, j));
    for (int j = 0; j < nq; ++j) emit(i, qd + j, -d.centroidal_matrix(row, j));
  }
}

void MomentumConstraint::addKinematicGradient(const KnotKinematics& kk, const double* lambda, double* grad) const {
  const int nq = static_cast<int>(kk.data.centroidal_matrix.cols());
  for (int j = 0; j < nq; ++j) {
    for (int i = 0; i < rows(); ++i) {
      grad[j] -= lambda[i] * kk.data.momentum_dq(first_ + i, j);
      grad[nq + j] -= lambda[i] * kk.data.centroidal_matrix(first_ + i, j);
    }
  }
}

}  // namespace momentum
