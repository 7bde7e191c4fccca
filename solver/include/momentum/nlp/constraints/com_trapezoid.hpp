#pragma once
// Paper eq. (15), 3 rows per interval k: r[k] − r[k−1] − dt/2 (ṙ[k] + ṙ[k−1]) = 0 (m).
#include "momentum/nlp/constraint_term.hpp"

namespace momentum {

class ComTrapezoidConstraint final : public ConstraintTerm {
 public:
  const char* name() const override { return "com_trapezoid"; }
  int rows() const override { return 3; }
  bool perInterval() const override { return true; }
  void setProblem(const PlanningProblem& problem) override { dt_ = problem.dt; }
  void calc(const TermContext& c, int k, double* g) const override;
  void calcDiff(const TermContext& c, int k, EntrySink emit) const override;

 private:
  double dt_ = 0.0;
};

}  // namespace momentum
