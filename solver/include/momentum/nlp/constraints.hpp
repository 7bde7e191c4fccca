#pragma once
// The constraints of the trajectory optimization (paper eq. 9-17 and the contact's friction cone),
// row by row in a fixed order:
//   per knot k = 0..N:  (9)  m r̈ − F − m g = 0                                   3 rows
//                       (10) ḣ − [F + m g; (c − r) × F + τ_z e_z] = 0              6 rows
//                       (11) h − [m ṙ; A_k(q) q̇] = 0                               6 rows
//                       (17) r − com(q) = 0                                        3 rows
//                       friction μ² F_z² − F_x² − F_y² ≥ 0                         1 row
//   per interval k = 1..N: (12) q, (13) q̇, (14) h backward Euler; (15) COM trapezoid   19+19+6+3 rows
// (11) ties the linear momentum to the COM velocity ṙ, so (16) ṙ[k] − ṙ[k−1] = r̈[k] dt follows from
// (9), (10), (11) and (14); stating it again would make the constraint Jacobian rank-deficient.
#include "momentum/model/model.hpp"
#include "momentum/nlp/knot_evaluator.hpp"
#include "momentum/nlp/problem.hpp"
#include "momentum/nlp/scaling.hpp"

namespace momentum {

class TrajectoryConstraints {
 public:
  static constexpr int kKnotRows = 3 + 6 + 6 + 3 + 1;

  TrajectoryConstraints(const Model& model, const VariableLayout& layout);

  int size() const { return layout_.knots() * kKnotRows + (layout_.knots() - 1) * intervalRows(); }
  int intervalRows() const { return 2 * layout_.nq() + 6 + 3; }
  int nonZeros() const { return non_zeros_; }
  void setProblem(const PlanningProblem& problem) {
    dt_ = problem.dt;
    mu_ = problem.friction_coefficient;
  }

  void bounds(double* lower, double* upper) const;
  // Ipopt's g_scaling: 1 / typical size of each row's terms.
  void rowScaling(const TypicalMagnitudes& typical, double* scaling) const;
  void values(const double* x, const KnotEvaluator& eval, double* g) const;
  void jacobianStructure(int* rows, int* cols) const;
  void jacobianValues(const double* x, const KnotEvaluator& eval, double* values) const;

  // λ-weighted second derivatives of the rows that are nonlinear in the variables alone — the
  // contact moment (c − r) × F and the friction cone — through add(global_i, global_j, value), i >= j.
  template <class Add>
  void addHessian(const double* x, const double* lambda, int k, Add&& add) const;

  // Row of the first constraint of knot k (the point constraints).
  int knotRow(int k) const { return k * kKnotRows; }

 private:
  template <class Emit>
  void walkJacobian(const double* x, const KnotEvaluator& eval, Emit&& emit) const;

  const Model& model_;
  const VariableLayout& layout_;
  double dt_ = 0.1;
  double mu_ = 0.8;
  int non_zeros_ = 0;
};

template <class Add>
void TrajectoryConstraints::addHessian(const double* x, const double* lambda, int k, Add&& add) const {
  // Row block (10) angular: −λᵀ (d × F) with d = (p_x, p_y, 0) − r. Its Hessian couples d and F
  // through −∂²(λᵀ [d]× F)/∂d∂F = [λ]× (rows d, columns F).
  const double* l = lambda + knotRow(k) + 3 + 3;
  const Matrix3 lx = skew(Vector3(l[0], l[1], l[2]));
  const int f = layout_.force(k), r = layout_.com(k), q = layout_.q(k);
  for (int j = 0; j < 3; ++j) {
    add(f + j, q + kBallX, lx(0, j));
    add(f + j, q + kBallY, lx(1, j));
    for (int i = 0; i < 3; ++i) add(f + j, r + i, -lx(i, j));
  }
  // Friction row: λ (μ² F_z² − F_x² − F_y²).
  const double lf = lambda[knotRow(k) + 18];
  add(f, f, -2.0 * lf);
  add(f + 1, f + 1, -2.0 * lf);
  add(f + 2, f + 2, 2.0 * mu_ * mu_ * lf);
  (void)x;
}

}  // namespace momentum
