#pragma once
// The contact's friction cone (beyond the paper), 1 row per knot: μ² F_z² − F_x² − F_y² ≥ 0 (N²).
#include "momentum/nlp/constraint_term.hpp"

namespace momentum {

class FrictionConeConstraint final : public ConstraintTerm {
 public:
  const char* name() const override { return "friction_cone"; }
  int rows() const override { return 1; }
  void setProblem(const PlanningProblem& problem) override { mu_ = problem.friction_coefficient; }
  void bounds(double* lower, double* upper) const override;
  void rowScaling(const TypicalMagnitudes& typical, double* scaling) const override;
  void calc(const TermContext& c, int k, double* g) const override;
  void calcDiff(const TermContext& c, int k, EntrySink emit) const override;
  void addHessian(const TermContext& c, int k, const double* lambda, EntrySink add) const override;

 private:
  double mu_ = 0.0;
};

}  // namespace momentum
