#include "momentum/nlp/constraints/com_trapezoid.hpp"

namespace momentum {

void ComTrapezoidConstraint::calc(const TermContext& c, int k, double* g) const {
  const double* x = c.x;
  const int r = c.layout.com(k), r0 = c.layout.com(k - 1), v = c.layout.comVelocity(k),
            v0 = c.layout.comVelocity(k - 1);
  for (int j = 0; j < 3; ++j) g[j] = x[r + j] - x[r0 + j] - 0.5 * dt_ * (x[v + j] + x[v0 + j]);
}

void ComTrapezoidConstraint::calcDiff(const TermContext& c, int k, EntrySink emit) const {
  for (int j = 0; j < 3; ++j) {
    emit(j, c.layout.com(k) + j, 1.0);
    emit(j, c.layout.com(k - 1) + j, -1.0);
    emit(j, c.layout.comVelocity(k) + j, -0.5 * dt_);
    emit(j, c.layout.comVelocity(k - 1) + j, -0.5 * dt_);
  }
}

}  // namespace momentum
