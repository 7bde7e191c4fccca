#include "momentum/nlp/constraints/integration_step.hpp"

#include <cmath>

namespace momentum {

void IntegrationStepConstraint::setProblem(const PlanningProblem& problem) {
  for (size_t i = 0; i < parts_.size(); ++i)
    weights_[i] = parts_[i].coefficient * std::pow(problem.dt, parts_[i].dt_power);
}

void IntegrationStepConstraint::rowScaling(const TypicalMagnitudes& typical, double* scaling) const {
  std::vector<double> knot(static_cast<size_t>(layout_.perKnot()));
  knotVariableScaling(typical, layout_, knot.data());
  for (int i = 0; i < size_; ++i) scaling[i] = knot[static_cast<size_t>(value_ + i)];
}

void IntegrationStepConstraint::calc(const TermContext& c, int k, double* g) const {
  const double* now = c.x + c.layout.knot(k);
  const double* before = c.x + c.layout.knot(k - 1);
  for (int j = 0; j < size_; ++j) g[j] = now[value_ + j] - before[value_ + j];
  for (size_t i = 0; i < parts_.size(); ++i) {
    const double* z = (parts_[i].previous ? before : now) + parts_[i].offset;
    for (int j = 0; j < size_; ++j) g[j] -= weights_[i] * z[j];
  }
}

void IntegrationStepConstraint::calcDiff(const TermContext& c, int k, EntrySink emit) const {
  const int now = c.layout.knot(k), before = c.layout.knot(k - 1);
  for (int j = 0; j < size_; ++j) {
    emit(j, now + value_ + j, 1.0);
    emit(j, before + value_ + j, -1.0);
    for (size_t i = 0; i < parts_.size(); ++i) {
      emit(j, (parts_[i].previous ? before : now) + parts_[i].offset + j, -weights_[i]);
    }
  }
}

}  // namespace momentum
