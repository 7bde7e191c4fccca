#pragma once
// Smoothness across knots: ∫ w |q⃛|² dt (w in s², against joint_acceleration_weight's ∫ |q̈|² dt).
// The cubic scheme's q̈ is linear over each interval, so q⃛ = (q̈[k] − q̈[k−1]) / dt there and the
// integral is exactly Σ_k w |q̈[k] − q̈[k−1]|² / dt; the Hermite–Simpson scheme's is quadratic (below).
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
  // The inputs of one interval's integral, per coordinate: y = (q̇[k−1], q̈[k−1], q̇[k], q̈[k]).
  enum Input { kQd0, kQdd0, kQd1, kQdd1, kInputs };

  JointJerkCost(const VariableLayout& layout, double weight, double dt);

  bool active() const { return weight_ > 0.0; }
  double value(const double* x) const;
  void addGradient(const double* x, double* grad) const;
  // Its Hessian (constant): the same 4 × 4 block over each interval's y, for every coordinate.
  // Cubic scheme: q̈ linear, only the q̈ entries (±2w/dt). With quartic intervals (Hermite–Simpson)
  // q̈ is quadratic through q̈[k−1], the midpoint's q̈_m and q̈[k], q⃛ linear, and the integral is
  // w/dt uᵀ G u, u = (q̈[k−1], q̈_m, q̈[k]), G_ij = ∫₀¹ L_i' L_j' over the quadratic's Lagrange basis
  // on 0, ½, 1; q̈_m is a combination of y (MidpointWeights), so q̇ enters as well.
  double hessian(int a, int b) const { return 2.0 * weight_ / dt_ * gram_[a][b]; }
  // Whether the block has q̇ entries (quartic intervals).
  bool throughVelocities() const { return layout_->quarticIntervals(); }

 private:
  const VariableLayout* layout_;  // a pointer: a CostSum assigns a new term on each task
  double weight_;
  double dt_;
  double gram_[kInputs][kInputs] = {};  // Mᵀ G M, u = M y
};

}  // namespace momentum
