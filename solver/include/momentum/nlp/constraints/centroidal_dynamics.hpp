#pragma once
// Paper eq. (10), 6 rows per knot: ḣ − [F + m g; (c − r) × F + τ_z e_z] = 0 (N; N m), with the
// contact point c = (p_x, p_y, 0) under the ball centre and the floor's vertical torque τ_z.
#include "momentum/nlp/constraint_term.hpp"

namespace momentum {

class CentroidalDynamicsConstraint final : public ConstraintTerm {
 public:
  explicit CentroidalDynamicsConstraint(const Model& model) : mass_(model.total_mass), gravity_(0, 0, -model.gravity) {}
  const char* name() const override { return "centroidal_dynamics"; }
  int rows() const override { return 6; }
  void rowScaling(const TypicalMagnitudes& typical, double* scaling) const override;
  void calc(const TermContext& c, int k, double* g) const override;
  void calcDiff(const TermContext& c, int k, EntrySink emit) const override;
  void addHessian(const TermContext& c, int k, const double* lambda, EntrySink add) const override;

 private:
  double mass_;
  Vector3 gravity_;
};

}  // namespace momentum
