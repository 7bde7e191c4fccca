#include "momentum/nlp/constraints/com_position.hpp"

namespace momentum {

void ComPositionConstraint::calc(const TermContext& c, int k, double* g) const {
  Eigen::Map<Vector3>{g} = Eigen::Map<const Vector3>(c.x + c.layout.com(k)) - c.eval.knot(k).data.com;
}

void ComPositionConstraint::calcDiff(const TermContext& c, int k, EntrySink emit) const {
  const Data& d = c.eval.knot(k).data;
  for (int i = 0; i < 3; ++i) {
    emit(i, c.layout.com(k) + i, 1.0);
    for (int j = 0; j < c.layout.nq(); ++j) emit(i, c.layout.q(k) + j, -d.com_jacobian(i, j));
  }
}

void ComPositionConstraint::addKinematicGradient(const KnotKinematics& kk, const double* lambda, double* grad) const {
  const int nq = static_cast<int>(kk.data.com_jacobian.cols());
  for (int j = 0; j < nq; ++j) {
    for (int i = 0; i < 3; ++i) grad[j] -= lambda[i] * kk.data.com_jacobian(i, j);
  }
}

}  // namespace momentum
