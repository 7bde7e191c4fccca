#pragma once
// The cost of the whole trajectory: the running terms integrated over time (weight dt at every
// knot, dt / 2 at the last), so that a finer grid refines the same motion instead of weighing it
// more; plus the terminal cost, the goal terms at the last knot times terminal_weight (Crocoddyl's
// integrated running model and terminal model). Evaluates values, gradients and Gauss-Newton
// Hessian blocks on a caller's CostSum::Data (one per thread).
#include "momentum/nlp/cost_term.hpp"
#include "momentum/nlp/costs/joint_jerk.hpp"
#include "momentum/nlp/entry_sink.hpp"

namespace momentum {

class CostSum {
 public:
  struct Data {
    std::vector<CostData> terms;  // one per term, in order
  };

  explicit CostSum(const VariableLayout& layout) : layout_(layout), jerk_(layout, 0.0, 1.0) {}

  // dt: the interval's length (s); terminal_weight: the goal terms' multiplier at the last knot;
  // jerk_weight: the one term across knots (JointJerkCost; 0: none).
  void setTerms(CostTerms terms, double dt, double terminal_weight, double jerk_weight = 0.0);
  const CostTerms& terms() const { return terms_; }
  const JointJerkCost& jerk() const { return jerk_; }
  Data createData() const;

  double value(const double* x, const KnotEvaluator& eval, Data& data) const;
  void gradient(const double* x, const KnotEvaluator& eval, Data& data, double* grad) const;
  // Adds scale · 2 Jᵀ W J of knot k's terms through add(local_i, local_j, value), i >= j (knot
  // offsets). With include_kinematic = false the kinematic terms are left out (their curvature
  // comes from differencing addKinematicGradient instead).
  void addGaussNewton(const double* x, const KnotEvaluator& eval, int k, double scale, bool include_kinematic,
                      Data& data, EntrySink add) const;
  // scale · the gradient over q of knot k's kinematic terms at kinematics `kk`, added to grad_q.
  void addKinematicGradient(const double* x, const KnotKinematics& kk, int k, double scale, Data& data,
                            double* grad_q) const;
  // The term's weight at knot k: its quadrature weight, and the terminal weight for a goal at the end.
  // The trapezoid's, but the first knot weighs a whole dt: its q̈ is the plan's to choose, and with
  // dt / 2 on it base_goal's re-plan 0.1 s along its plan took 60 iterations instead of 10 (and 83
  // cold); the rule still converges, its sum over the knots is the horizon plus dt / 2.
  double knotWeight(const CostTerm& term, int k) const {
    const bool last = k == layout_.knots() - 1;
    const double running = last ? 0.5 * dt_ : dt_;
    return term.goal() && last ? running + terminal_weight_ : running;
  }

 private:
  const VariableLayout& layout_;
  CostTerms terms_;
  JointJerkCost jerk_;
  double dt_ = 0.0;
  double terminal_weight_ = 0.0;
};

}  // namespace momentum
