#pragma once
// Paper eq. (11), 3 or 6 rows per knot: h − A(q) q̇ = 0 (kg m/s; N m s), the full model's centroidal
// momentum about the COM. The paper's scheme ties the angular rows only (its linear momentum is m ṙ
// with a trapezoidal COM, which a backward-Euler q cannot also match); the cubic scheme ties both.
#include "momentum/nlp/constraint_term.hpp"

namespace momentum {

class MomentumConstraint final : public ConstraintTerm {
 public:
  // first_row 0: linear and angular; 3: angular only.
  explicit MomentumConstraint(int first_row) : first_(first_row) {}
  const char* name() const override { return first_ == 0 ? "momentum" : "angular_momentum"; }
  int rows() const override { return 6 - first_; }
  void rowScaling(const TypicalMagnitudes& typical, double* scaling) const override;
  void calc(const TermContext& c, int k, double* g) const override;
  void calcDiff(const TermContext& c, int k, EntrySink emit) const override;
  bool kinematic() const override { return true; }
  void addKinematicGradient(const KnotKinematics& kk, const double* lambda, double* grad) const override;

 private:
  int first_;
};

}  // namespace momentum
