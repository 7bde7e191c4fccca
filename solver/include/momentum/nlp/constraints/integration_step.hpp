#pragma once
// One integration step per interval k of one block y of variables:
//   y[k] − y[k−1] − Σ_i c_i dt^p_i z_i = 0,
// each z_i a block of the same size at knot k − 1 or k. The schemes (constraint_set.cpp) are lists
// of these: backward Euler (paper eq. 12-14: z = ẏ[k], c = 1, p = 1), the trapezoid (eq. 15 and
// the cubic scheme's q̇ with q̈), and the cubic spline's q with q̇, q̈ (Taylor to third order with q̈
// linear over the interval).
#include <vector>

#include "momentum/nlp/constraint_term.hpp"

namespace momentum {

struct StepPart {
  int offset;          // of z within a knot (VariableLayout::knot(0) + …)
  bool previous;       // z at knot k − 1, else at k
  double coefficient;  // c
  int dt_power;        // p
};

class IntegrationStepConstraint final : public ConstraintTerm {
 public:
  // y at knot offset `value`, `size` entries, stepped by `parts`.
  IntegrationStepConstraint(const char* name, const VariableLayout& layout, int value, int size,
                            std::vector<StepPart> parts)
      : name_(name), layout_(layout), value_(value), size_(size), parts_(std::move(parts)), weights_(parts_.size()) {}
  const char* name() const override { return name_; }
  int rows() const override { return size_; }
  bool perInterval() const override { return true; }
  void setProblem(const PlanningProblem& problem) override;
  // The rows are in y's units and scaled as y is (scaling.hpp).
  void rowScaling(const TypicalMagnitudes& typical, double* scaling) const override;
  void calc(const TermContext& c, int k, double* g) const override;
  void calcDiff(const TermContext& c, int k, EntrySink emit) const override;

 private:
  const char* name_;
  const VariableLayout& layout_;
  int value_, size_;
  std::vector<StepPart> parts_;
  std::vector<double> weights_;  // c_i dt^p_i
};

}  // namespace momentum
