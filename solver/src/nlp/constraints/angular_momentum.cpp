#include "momentum/nlp/constraints/angular_momentum.hpp"

namespace momentum {

void AngularMomentumConstraint::rowScaling(const TypicalMagnitudes& typical, double* scaling) const {
  for (int i = 0; i < 3; ++i) scaling[i] = 1.0 / typical.angular_momentum;
}

void AngularMomentumConstraint::calc(const TermContext& c, int k, double* g) const {
  const Eigen::Map<const Vector3> h(c.x + c.layout.momentum(k) + 3);
  Eigen::Map<Vector3>{g} = h - c.eval.knot(k).data.momentum.tail<3>();
}

void AngularMomentumConstraint::calcDiff(const TermContext& c, int k, EntrySink emit) const {
  const Data& d = c.eval.knot(k).data;
  const int nq = c.layout.nq(), q = c.layout.q(k), qd = c.layout.qd(k);
  for (int i = 0; i < 3; ++i) {
    emit(i, c.layout.momentum(k) + 3 + i, 1.0);
    for (int j = 0; j < nq; ++j) emit(i, q + j, -d.momentum_dq(3 + i, j));
    for (int j = 0; j < nq; ++j) emit(i, qd + j, -d.centroidal_matrix(3 + i, j));
  }
}

void AngularMomentumConstraint::addKinematicGradient(const KnotKinematics& kk, const double* lambda,
                                                     double* grad) const {
  const int nq = static_cast<int>(kk.data.centroidal_matrix.cols());
  for (int j = 0; j < nq; ++j) {
    for (int i = 0; i < 3; ++i) {
      grad[j] -= lambda[i] * kk.data.momentum_dq(3 + i, j);
      grad[nq + j] -= lambda[i] * kk.data.centroidal_matrix(3 + i, j);
    }
  }
}

}  // namespace momentum
