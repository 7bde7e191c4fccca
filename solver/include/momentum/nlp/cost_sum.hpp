#pragma once
// The cost of the whole trajectory: the sum of its terms over the knots, the goal terms counted
// terminal_weight times at the last knot. Evaluates values, gradients and Gauss-Newton Hessian
// blocks on a caller's CostSum::Data (one per thread).
#include "momentum/nlp/cost_term.hpp"
#include "momentum/nlp/entry_sink.hpp"

namespace momentum {

class CostSum {
 public:
  struct Data {
    std::vector<CostData> terms;  // one per term, in order
  };

  explicit CostSum(const VariableLayout& layout) : layout_(layout) {}

  void setTerms(CostTerms terms, double terminal_weight);
  const CostTerms& terms() const { return terms_; }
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
  double knotWeight(const CostTerm& term, int k) const {
    return term.goal() && k == layout_.knots() - 1 ? terminal_weight_ : 1.0;
  }

 private:
  const VariableLayout& layout_;
  CostTerms terms_;
  double terminal_weight_ = 1.0;
};

}  // namespace momentum
