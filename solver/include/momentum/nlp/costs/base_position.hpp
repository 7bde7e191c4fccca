#pragma once
// Ball position goal: r = (p_x, p_y) − p_S^d (m).
#include "momentum/nlp/cost_term.hpp"

namespace momentum {

class BasePositionCost final : public CostTerm {
 public:
  static std::unique_ptr<CostTerm> make(const Model& model, const VariableLayout& layout,
                                        const PlanningProblem& problem);
  // Turns the term on in `problem` (for the Hessian's sparsity and the per-term test).
  static void enable(const Model& model, PlanningProblem& problem);
  BasePositionCost(const VariableLayout& layout, const Eigen::Vector2d& goal, const Eigen::Vector2d& weight);

  const char* name() const override { return "base_position"; }
  bool goal() const override { return true; }
  bool diagonal() const override { return true; }
  void calc(CostData& data, const KnotPoint& point) const override;

 private:
  Eigen::Vector2d goal_;
};

}  // namespace momentum
