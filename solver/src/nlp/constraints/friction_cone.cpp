#include "momentum/nlp/constraints/friction_cone.hpp"

namespace momentum {

void FrictionConeConstraint::bounds(double* lower, double* upper) const {
  lower[0] = 0.0;
  upper[0] = kIpoptInfinity;
}

void FrictionConeConstraint::rowScaling(const TypicalMagnitudes& typical, double* scaling) const {
  scaling[0] = 1.0 / (typical.force * typical.force);
}

void FrictionConeConstraint::calc(const TermContext& c, int k, double* g) const {
  const double* f = c.x + c.layout.force(k);
  g[0] = mu_ * mu_ * f[2] * f[2] - f[0] * f[0] - f[1] * f[1];
}

void FrictionConeConstraint::calcDiff(const TermContext& c, int k, EntrySink emit) const {
  const int f = c.layout.force(k);
  emit(0, f, -2.0 * c.x[f]);
  emit(0, f + 1, -2.0 * c.x[f + 1]);
  emit(0, f + 2, 2.0 * mu_ * mu_ * c.x[f + 2]);
}

void FrictionConeConstraint::addHessian(const TermContext& c, int k, const double* lambda, EntrySink add) const {
  const int f = c.layout.force(k);
  add(f, f, -2.0 * lambda[0]);
  add(f + 1, f + 1, -2.0 * lambda[0]);
  add(f + 2, f + 2, 2.0 * mu_ * mu_ * lambda[0]);
}

}  // namespace momentum
