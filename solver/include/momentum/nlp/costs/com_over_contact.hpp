#pragma once
// Balance: the COM over the contact point, r = (r_x − p_x, r_y − p_y) (m), Q_com of paper eq. (8).
#include "momentum/nlp/cost_term.hpp"

namespace momentum {

class ComOverContactCost final : public CostTerm {
 public:
  static std::unique_ptr<CostTerm> make(const Model& model, const VariableLayout& layout,
                                        const PlanningProblem& problem);
  // Turns the term on in `problem` (for the Hessian's sparsity and the per-term test).
  static void enable(const Model& model, PlanningProblem& problem);
  ComOverContactCost(const VariableLayout& layout, double weight);

  const char* name() const override { return "com_over_contact"; }
  CostData createData() const override;
  void calc(CostData& data, const KnotPoint& point) const override;
};

}  // namespace momentum
