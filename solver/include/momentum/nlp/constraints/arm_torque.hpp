#pragma once
// Actuator limits of the arms (beyond the paper), one row per arm joint per knot:
// −τ_max ≤ [M(q) q̈ + C(q, q̇) q̇ + G(q)]_arm ≤ τ_max (N m), the full model's inverse dynamics; the
// arm motors drive their joints directly (S's arm rows are the identity). The exact Hessian
// differences their gradient along q, as the kinematic rows'.
#include "momentum/nlp/constraint_term.hpp"

namespace momentum {

class ArmTorqueConstraint final : public ConstraintTerm {
 public:
  explicit ArmTorqueConstraint(const Model& model);
  const char* name() const override { return "arm_torque"; }
  int rows() const override { return static_cast<int>(limit_.size()); }
  void bounds(double* lower, double* upper) const override;
  void rowScaling(const TypicalMagnitudes& typical, double* scaling) const override;
  void calc(const TermContext& c, int k, double* g) const override;
  void calcDiff(const TermContext& c, int k, EntrySink emit) const override;
  bool kinematic() const override { return true; }
  bool throughAcceleration() const override { return true; }
  bool throughInverseDynamics() const override { return true; }
  void addKinematicGradient(const KnotKinematics& kk, const double* lambda, double* grad) const override;
  void addInverseDynamicsMultipliers(const double* lambda, double* per_coordinate) const override;

 private:
  VectorX limit_;  // N m, per arm joint
};

}  // namespace momentum
