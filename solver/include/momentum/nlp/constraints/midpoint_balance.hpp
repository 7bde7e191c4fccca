#pragma once
// Hermite–Simpson's second collocation point for the balance, 2 rows per interval: the full model's
// horizontal angular-momentum balance about the contact, [ḣ_G + (r − c) × (ḣ_lin − m g)]_xy = 0 (N m),
// at the interval's midpoint, on the scheme's quartic (KnotEvaluator's MidpointKinematics, from
// MidpointWeights). The knots' momentum-rate and centroidal rows make it hold at the knots; with
// it the residual along the plan's curve has three zeros per interval instead of two. On the cubic
// spline (q̈ linear) the same rows over-constrain the plan: for a point mass over a moving contact
// they force the lean's acceleration to vanish at every midpoint.
// The contact force and the floor's τ_z have no moment about the contact, so neither appears.
#include "momentum/nlp/constraint_term.hpp"

namespace momentum {

class MidpointBalanceConstraint final : public ConstraintTerm {
 public:
  explicit MidpointBalanceConstraint(const Model& model) : weight_(0, 0, -model.total_mass * model.gravity) {}
  const char* name() const override { return "midpoint_balance"; }
  int rows() const override { return 2; }
  bool perInterval() const override { return true; }
  void rowScaling(const TypicalMagnitudes& typical, double* scaling) const override;
  void calc(const TermContext& c, int k, double* g) const override;
  void calcDiff(const TermContext& c, int k, EntrySink emit) const override;
  // Its curvature couples all of knot k − 1's (q, q̇, q̈) with knot k's (q̇, q̈): a dense block
  // per interval in the Hessian (LagrangianHessian's midpoint blocks).
  bool atMidpoint() const override { return true; }
  void midpointGradient(const MidpointKinematics& m, const double* lambda, double* grad) const override;
  void midpointVelocityHessian(const MidpointKinematics& m, const double* lambda, const Eigen::Ref<const MatrixX>& h_aq,
                               MatrixX& h_vv) const override;

 private:
  Vector3 weight_;
};

}  // namespace momentum
