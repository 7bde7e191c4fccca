#pragma once
// Paper eq. (12)-(14), per interval k: the backward-Euler step y[k] − y[k−1] − dt ẏ[k] = 0 of one
// block of variables y with its derivative ẏ: q with q̇ (12), q̇ with q̈ (13), h with ḣ (14).
#include "momentum/nlp/constraint_term.hpp"

namespace momentum {

class BackwardEulerConstraint final : public ConstraintTerm {
 public:
  // y and ẏ at knot offsets `value` and `rate` (VariableLayout::knot), `size` of each.
  BackwardEulerConstraint(const char* name, const VariableLayout& layout, int value, int rate, int size)
      : name_(name), layout_(layout), value_(value), rate_(rate), size_(size) {}
  const char* name() const override { return name_; }
  int rows() const override { return size_; }
  bool perInterval() const override { return true; }
  void setProblem(const PlanningProblem& problem) override { dt_ = problem.dt; }
  // The rows are in y's units and scaled as y is (scaling.hpp).
  void rowScaling(const TypicalMagnitudes& typical, double* scaling) const override;
  void calc(const TermContext& c, int k, double* g) const override;
  void calcDiff(const TermContext& c, int k, EntrySink emit) const override;

 private:
  const char* name_;
  const VariableLayout& layout_;
  int value_, rate_, size_;
  double dt_ = 0.0;
};

}  // namespace momentum
