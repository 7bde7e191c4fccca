#include "momentum/nlp/constraints/com_dynamics.hpp"

namespace momentum {

void ComDynamicsConstraint::rowScaling(const TypicalMagnitudes& typical, double* scaling) const {
  for (int i = 0; i < 3; ++i) scaling[i] = 1.0 / typical.force;
}

void ComDynamicsConstraint::calc(const TermContext& c, int k, double* g) const {
  const Eigen::Map<const Vector3> rdd(c.x + c.layout.comAcceleration(k)), force(c.x + c.layout.force(k));
  Eigen::Map<Vector3>{g} = mass_ * rdd - force - mass_ * gravity_;
}

void ComDynamicsConstraint::calcDiff(const TermContext& c, int k, EntrySink emit) const {
  for (int i = 0; i < 3; ++i) {
    emit(i, c.layout.comAcceleration(k) + i, mass_);
    emit(i, c.layout.force(k) + i, -1.0);
  }
}

}  // namespace momentum
