#pragma once
// One constraint of the trajectory optimization (paper eq. 9-17, the friction cone), owning one
// block of rows at every knot or on every interval (TOWR's constraint classes). Terms are shared
// read-only by every thread; what they compute goes straight into the caller's arrays.
#include "momentum/nlp/entry_sink.hpp"
#include "momentum/nlp/problem.hpp"
#include "momentum/nlp/row_layout.hpp"
#include "momentum/nlp/scaling.hpp"
#include "momentum/nlp/term_context.hpp"

namespace momentum {

// Ipopt's infinity (its nlp_upper_bound_inf default is 1e19): a bound beyond it is none.
constexpr double kIpoptInfinity = 2e19;

class ConstraintTerm {
 public:
  virtual ~ConstraintTerm() = default;
  ConstraintTerm() = default;
  ConstraintTerm(const ConstraintTerm&) = delete;
  ConstraintTerm& operator=(const ConstraintTerm&) = delete;

  virtual const char* name() const = 0;
  virtual int rows() const = 0;  // per knot, or per interval
  // One block per interval k = 1..N (coupling knots k − 1 and k) instead of per knot.
  virtual bool perInterval() const { return false; }
  virtual void setProblem(const PlanningProblem&) {}

  // Bounds of the term's rows; equalities (0, 0) unless overridden.
  virtual void bounds(double* lower, double* upper) const;
  // An inequality on the state alone: the initial state is given (knot 0's q, q̇ are fixed), so its
  // rows at knot 0 are not the planner's to meet and are left unbounded. Bounded, a start a
  // millimetre inside them (a measured or predicted state of a re-plan) made every plan infeasible.
  virtual bool waivedAtStart() const { return false; }
  // Ipopt's g_scaling of the term's rows: 1 / the typical size of their terms; 1 unless overridden.
  virtual void rowScaling(const TypicalMagnitudes& typical, double* scaling) const;

  // The rows at knot (or interval) k, written to g[0 .. rows()).
  virtual void calc(const TermContext& c, int k, double* g) const = 0;
  // Their Jacobian: emit(row within the term, global column, value), the same entries in the same
  // order at every iterate.
  virtual void calcDiff(const TermContext& c, int k, EntrySink emit) const = 0;

  // λ-weighted second derivatives of the rows' part that is nonlinear in the variables alone,
  // through add(global_i, global_j, value), i >= j; `lambda` holds this term's rows at k.
  virtual void addHessian(const TermContext&, int, const double* /*lambda*/, EntrySink) const {}

  // Rows through the kinematic model (com(q), A(q) q̇, the momentum rate): Σ_i λ_i ∇g_i over knot
  // k's (q, q̇, q̈), at kinematics `kk`, added to grad[0 .. 3 nq). It must be linear in q̇, or be the
  // momentum rate (throughAcceleration): the exact Hessian differences it along q only.
  virtual bool kinematic() const { return false; }
  // Rows through ḣ = A(q) q̈ + Ȧ(q, q̇) q̇ (the knot's kinematics then include the momentum rate):
  // quadratic in q̇, with a (q̇, q̇) curvature the Hessian takes from their (q̈, q) block.
  virtual bool throughAcceleration() const { return false; }
  // Rows through the full model's inverse dynamics τ = M(q) q̈ + C(q, q̇) q̇ + G(q): λᵀ g = Σ_c w_c τ_c
  // with weights w(q, λ). The Hessian's sweep takes their gradient from the weighted inverse
  // dynamics (weighted_inverse_dynamics.hpp) instead of addKinematicGradient, and their (q̇, q̇)
  // curvature analytically. The term gives the weights at q, added to per_coordinate[0 .. nq), and
  // the gradient of the weights themselves, Σ_c τ_c ∇w_c over (q, q̇, q̈), added to grad[0 .. 3 nq).
  virtual bool throughInverseDynamics() const { return false; }
  virtual void addInverseDynamicsWeights(const Eigen::Ref<const VectorX>& /*q*/, const double* /*lambda*/,
                                         double* /*per_coordinate*/) const {}
  virtual void addInverseDynamicsWeightGradient(const Eigen::Ref<const VectorX>& /*q*/,
                                                const Eigen::Ref<const VectorX>& /*tau*/, const double* /*lambda*/,
                                                double* /*grad*/) const {}
  // Rows whose curvature the Hessian leaves out (Gauss-Newton on them): inequalities whose
  // multipliers are zero except where a limit is active.
  virtual bool curvatureOmitted() const { return false; }
  virtual void addKinematicGradient(const KnotKinematics&, const double* /*lambda*/, double* /*grad*/) const {}
  // Whether row `row`'s gradient can change along q_coordinate at all. A term that says so per row
  // (sweptRowByRow) has only those rows differenced along each q_j by the exact Hessian's sweep:
  // the others' curvature along q_j is zero, and computing them again would cost as much as the
  // rest (addKinematicGradient skips rows whose λ is 0).
  virtual bool sweptRowByRow() const { return false; }
  virtual bool rowMovesWith(int /*row*/, int /*coordinate*/) const { return true; }

  // Rows at an interval's midpoint (KnotEvaluator::midpoint), through its (q, q̇, q̈) alone: the
  // exact Hessian differences their λ-weighted gradient over those along q (midpointGradient) and
  // takes the (q̇, q̇) block from the (q̈, q) block (midpointVelocityHessian), then maps both onto the
  // knots' variables the midpoint is made of.
  virtual bool atMidpoint() const { return false; }
  virtual void midpointGradient(const MidpointKinematics&, const double* /*lambda*/, double* /*grad*/) const {}
  virtual void midpointVelocityHessian(const MidpointKinematics&, const double* /*lambda*/,
                                       const Eigen::Ref<const MatrixX>& /*h_aq*/, MatrixX& /*h_vv*/) const {}

  const RowBlock& block() const { return block_; }
  void setBlock(const RowBlock& block) { block_ = block; }

 private:
  RowBlock block_;
};

}  // namespace momentum
