#pragma once
// Paper eq. (11), angular rows, 3 per knot: h_angular − A_angular(q) q̇ = 0 (N m s), the full
// model's centroidal angular momentum about the COM.
#include "momentum/nlp/constraint_term.hpp"

namespace momentum {

class AngularMomentumConstraint final : public ConstraintTerm {
 public:
  const char* name() const override { return "angular_momentum"; }
  int rows() const override { return 3; }
  void rowScaling(const TypicalMagnitudes& typical, double* scaling) const override;
  void calc(const TermContext& c, int k, double* g) const override;
  void calcDiff(const TermContext& c, int k, EntrySink emit) const override;
  bool kinematic() const override { return true; }
  void addKinematicGradient(const KnotKinematics& kk, const double* lambda, double* grad) const override;
};

}  // namespace momentum
