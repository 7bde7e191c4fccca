#pragma once
// Momentum rate: r = ḣ = [linear; angular] (N, N m), Q_h of paper eq. (8).
#include "momentum/nlp/cost_term.hpp"

namespace momentum {

class MomentumRateCost final : public CostTerm {
 public:
  static std::unique_ptr<CostTerm> make(const Model& model, const VariableLayout& layout,
                                        const PlanningProblem& problem);
  // Turns the term on in `problem` (for the Hessian's sparsity and the per-term test).
  static void enable(const Model& model, PlanningProblem& problem);
  MomentumRateCost(const VariableLayout& layout, const Vector6& weight);

  const char* name() const override { return "momentum_rate"; }
  bool diagonal() const override { return true; }
  void calc(CostData& data, const KnotPoint& point) const override;
};

}  // namespace momentum
