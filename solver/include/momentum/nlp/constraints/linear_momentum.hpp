#pragma once
// Paper eq. (11), linear rows, 3 per knot: h_linear − m ṙ = 0 (kg m/s).
#include "momentum/nlp/constraint_term.hpp"

namespace momentum {

class LinearMomentumConstraint final : public ConstraintTerm {
 public:
  explicit LinearMomentumConstraint(const Model& model) : mass_(model.total_mass) {}
  const char* name() const override { return "linear_momentum"; }
  int rows() const override { return 3; }
  void rowScaling(const TypicalMagnitudes& typical, double* scaling) const override;
  void calc(const TermContext& c, int k, double* g) const override;
  void calcDiff(const TermContext& c, int k, EntrySink emit) const override;

 private:
  double mass_;
};

}  // namespace momentum
