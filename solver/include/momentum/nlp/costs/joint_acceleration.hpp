#pragma once
// Smoothness: r = q̈ (rad/s², m/s²), Q_q̈ of paper eq. (8).
#include "momentum/nlp/cost_term.hpp"

namespace momentum {

class JointAccelerationCost final : public CostTerm {
 public:
  static std::unique_ptr<CostTerm> make(const Model& model, const VariableLayout& layout,
                                        const PlanningProblem& problem);
  // Turns the term on in `problem` (for the Hessian's sparsity and the per-term test).
  static void enable(const Model& model, PlanningProblem& problem);
  JointAccelerationCost(const VariableLayout& layout, const VectorX& weight);

  const char* name() const override { return "joint_acceleration"; }
  bool diagonal() const override { return true; }
  void calc(CostData& data, const KnotPoint& point) const override;
};

}  // namespace momentum
