#include "momentum/nlp/costs/base_position.hpp"

namespace momentum {

std::unique_ptr<CostTerm> BasePositionCost::make(const Model&, const VariableLayout& layout,
                                                 const PlanningProblem& problem) {
  if (!(problem.base_weight.maxCoeff() > 0.0)) return nullptr;
  return std::make_unique<BasePositionCost>(layout, problem.base_goal, problem.base_weight);
}

void BasePositionCost::enable(const Model&, PlanningProblem& problem) { problem.base_weight.setOnes(); }

BasePositionCost::BasePositionCost(const VariableLayout& layout, const Eigen::Vector2d& goal,
                                   const Eigen::Vector2d& weight)
    : CostTerm({layout.q(0) + kBallX, layout.q(0) + kBallY}, weight), goal_(goal) {}

void BasePositionCost::calc(CostData& data, const KnotPoint& point) const {
  data.residual << point.x[variables_[0]] - goal_.x(), point.x[variables_[1]] - goal_.y();
}

}  // namespace momentum
