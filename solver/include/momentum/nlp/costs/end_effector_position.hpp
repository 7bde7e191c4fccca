#pragma once
// End-effector position goal: r = p_EE(q) − p_goal, in {I} (m).
#include "momentum/nlp/cost_term.hpp"

namespace momentum {

class EndEffectorPositionCost final : public CostTerm {
 public:
  static std::unique_ptr<CostTerm> make(const Model& model, const VariableLayout& layout,
                                        const PlanningProblem& problem, int objective);
  // Turns the term on in `problem` (for the Hessian's sparsity and the per-term test).
  static void enable(const Model& model, PlanningProblem& problem, int objective);
  EndEffectorPositionCost(const VariableLayout& layout, int end_effector, int frame, const Vector3& goal,
                          const Vector3& weight);

  const char* name() const override { return "end_effector_position"; }
  bool goal() const override { return true; }
  bool kinematic() const override { return true; }
  void calc(CostData& data, const KnotPoint& point) const override;
  void calcDiff(CostData& data, const KnotPoint& point) const override;

 private:
  int end_effector_, frame_;
  Vector3 goal_;
};

}  // namespace momentum
