#include "momentum/nlp/constraints/linear_momentum.hpp"

namespace momentum {

void LinearMomentumConstraint::rowScaling(const TypicalMagnitudes& typical, double* scaling) const {
  for (int i = 0; i < 3; ++i) scaling[i] = 1.0 / typical.linear_momentum;
}

void LinearMomentumConstraint::calc(const TermContext& c, int k, double* g) const {
  const Eigen::Map<const Vector3> h(c.x + c.layout.momentum(k)), rd(c.x + c.layout.comVelocity(k));
  Eigen::Map<Vector3>{g} = h - mass_ * rd;
}

void LinearMomentumConstraint::calcDiff(const TermContext& c, int k, EntrySink emit) const {
  for (int i = 0; i < 3; ++i) {
    emit(i, c.layout.momentum(k) + i, 1.0);
    emit(i, c.layout.comVelocity(k) + i, -mass_);
  }
}

}  // namespace momentum
