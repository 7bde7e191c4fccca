#pragma once
// End-effector orientation goal: r = 2 vec(Q_goal⁻¹ ⊗ Q_EE(q)), the sign taken for the shorter
// rotation (rad for small errors).
#include "momentum/nlp/cost_term.hpp"

namespace momentum {

class EndEffectorOrientationCost final : public CostTerm {
 public:
  static std::unique_ptr<CostTerm> make(const Model& model, const VariableLayout& layout,
                                        const PlanningProblem& problem, int objective);
  // Turns the term on in `problem` (for the Hessian's sparsity and the per-term test).
  static void enable(const Model& model, PlanningProblem& problem, int objective);
  EndEffectorOrientationCost(const VariableLayout& layout, int end_effector, const Eigen::Quaterniond& goal,
                             const Vector3& weight);

  const char* name() const override { return "end_effector_orientation"; }
  bool goal() const override { return true; }
  bool kinematic() const override { return true; }
  void calc(CostData& data, const KnotPoint& point) const override;
  void calcDiff(CostData& data, const KnotPoint& point) const override;

 private:
  double sign(const KnotPoint& point) const;
  int end_effector_;
  Eigen::Quaterniond goal_inverse_;
};

}  // namespace momentum
