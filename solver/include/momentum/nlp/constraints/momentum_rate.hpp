#pragma once
// The cubic scheme's momentum rate, 6 rows per knot: ḣ − (A(q) q̈ + Ȧ(q, q̇) q̇) = 0 (N; N m), the full
// model's rate at the knot, so that the centroidal dynamics (10) hold for the robot there and not
// only for the h variables' differences.
#include "momentum/nlp/constraint_term.hpp"

namespace momentum {

class MomentumRateConstraint final : public ConstraintTerm {
 public:
  const char* name() const override { return "momentum_rate"; }
  int rows() const override { return 6; }
  void rowScaling(const TypicalMagnitudes& typical, double* scaling) const override;
  void calc(const TermContext& c, int k, double* g) const override;
  void calcDiff(const TermContext& c, int k, EntrySink emit) const override;
  bool kinematic() const override { return true; }
  bool throughAcceleration() const override { return true; }
  void addKinematicGradient(const KnotKinematics& kk, const double* lambda, double* grad) const override;
};

}  // namespace momentum
