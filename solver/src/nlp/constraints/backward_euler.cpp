#include "momentum/nlp/constraints/backward_euler.hpp"

#include <vector>

namespace momentum {

void BackwardEulerConstraint::rowScaling(const TypicalMagnitudes& typical, double* scaling) const {
  std::vector<double> knot(static_cast<size_t>(layout_.perKnot()));
  knotVariableScaling(typical, layout_, knot.data());
  for (int i = 0; i < size_; ++i) scaling[i] = knot[static_cast<size_t>(value_ + i)];
}

void BackwardEulerConstraint::calc(const TermContext& c, int k, double* g) const {
  const double* now = c.x + c.layout.knot(k);
  const double* before = c.x + c.layout.knot(k - 1);
  for (int j = 0; j < size_; ++j) g[j] = now[value_ + j] - before[value_ + j] - dt_ * now[rate_ + j];
}

void BackwardEulerConstraint::calcDiff(const TermContext& c, int k, EntrySink emit) const {
  const int now = c.layout.knot(k), before = c.layout.knot(k - 1);
  for (int j = 0; j < size_; ++j) {
    emit(j, now + value_ + j, 1.0);
    emit(j, before + value_ + j, -1.0);
    emit(j, now + rate_ + j, -dt_);
  }
}

}  // namespace momentum
