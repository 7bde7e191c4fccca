#pragma once
// Smoothness across knots: ∫ w |q⃛|² dt (w in s², against joint_acceleration_weight's ∫ |q̈|² dt).
// The cubic scheme's q̈ is linear over each interval, so q⃛ = (q̈[k] − q̈[k−1]) / dt there and the
// integral is exactly Σ_k w |q̈[k] − q̈[k−1]|² / dt.
//
// Why: with the acceleration cost alone the continuous problem's q̈ need not be continuous, and the
// plan's rest at the end (q̈[N] = 0, an instant's constraint on what is there the control) then
// costs nothing in the limit: q̈ drops to zero within the last interval, whatever dt, and the
// balance residual between the knots there converges slower than dt² (tests/bench/
// reference_convergence). A jerk cost makes q̈ a smooth function of time that rest at the end
// constrains like any state. Unlike the per-knot CostTerms it couples neighbouring knots: the
// Lagrangian Hessian carries its off-diagonal entries between them.
#include "momentum/nlp/variable_layout.hpp"

namespace momentum {

class JointJerkCost {
 public:
  JointJerkCost(const VariableLayout& layout, double weight, double dt);

  bool active() const { return weight_ > 0.0; }
  double value(const double* x) const;
  void addGradient(const double* x, double* grad) const;
  // Its Hessian (constant): diagonal(k) on each q̈ of knot k, coupling() between q̈_j[k] and q̈_j[k−1].
  double diagonal(int k) const;
  double coupling() const { return 2.0 * weight_ / dt_ * gram(0, 2); }
  // With midpoint accelerations (q̈ quadratic over each interval, through q̈[k−1], the midpoint's
  // q̈_m[k] and q̈[k]): q⃛ is linear and the integral is w/dt uᵀ G u, u = (q̈[k−1], q̈_m[k], q̈[k]),
  // G_ij = ∫₀¹ L_i' L_j' over the quadratic's Lagrange basis on 0, ½, 1. Entries: q̈_m[k] on its
  // diagonal, with q̈[k] (one knot's block) and with q̈[k−1] (across knots).
  double midpointDiagonal() const { return 2.0 * weight_ / dt_ * gram(1, 1); }
  double midpointWithEnd() const { return 2.0 * weight_ / dt_ * gram(1, 2); }
  double midpointWithStart() const { return 2.0 * weight_ / dt_ * gram(0, 1); }

 private:
  // G over (start, midpoint, end); without midpoint accelerations the middle is unused and G is
  // that of q̈ linear, [1 −1; −1 1] on (start, end).
  double gram(int i, int j) const;
  const VariableLayout* layout_;  // a pointer: a CostSum assigns a new term on each task
  double weight_;
  double dt_;
};

}  // namespace momentum
