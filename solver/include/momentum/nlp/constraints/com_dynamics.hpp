#pragma once
// Paper eq. (9), 3 rows per knot: m r̈ − F − m g = 0 (N).
#include "momentum/nlp/constraint_term.hpp"

namespace momentum {

class ComDynamicsConstraint final : public ConstraintTerm {
 public:
  explicit ComDynamicsConstraint(const Model& model) : mass_(model.total_mass), gravity_(0, 0, -model.gravity) {}
  const char* name() const override { return "com_dynamics"; }
  int rows() const override { return 3; }
  void rowScaling(const TypicalMagnitudes& typical, double* scaling) const override;
  void calc(const TermContext& c, int k, double* g) const override;
  void calcDiff(const TermContext& c, int k, EntrySink emit) const override;

 private:
  double mass_;
  Vector3 gravity_;
};

}  // namespace momentum
