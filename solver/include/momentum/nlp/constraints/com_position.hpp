#pragma once
// Paper eq. (17), 3 rows per knot: r − com(q) = 0 (m), the full model's COM.
#include "momentum/nlp/constraint_term.hpp"

namespace momentum {

class ComPositionConstraint final : public ConstraintTerm {
 public:
  const char* name() const override { return "com_position"; }
  int rows() const override { return 3; }
  void calc(const TermContext& c, int k, double* g) const override;
  void calcDiff(const TermContext& c, int k, EntrySink emit) const override;
  bool kinematic() const override { return true; }
  void addKinematicGradient(const KnotKinematics& kk, const double* lambda, double* grad) const override;
};

}  // namespace momentum
