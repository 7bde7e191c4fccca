#include "momentum/nlp/costs/momentum_rate.hpp"

namespace momentum {

std::unique_ptr<CostTerm> MomentumRateCost::make(const Model&, const VariableLayout& layout,
                                                 const PlanningProblem& problem) {
  if (!(problem.momentum_rate_weight.maxCoeff() > 0.0)) return nullptr;
  return std::make_unique<MomentumRateCost>(layout, problem.momentum_rate_weight);
}

void MomentumRateCost::enable(const Model&, PlanningProblem& problem) { problem.momentum_rate_weight.setOnes(); }

MomentumRateCost::MomentumRateCost(const VariableLayout& layout, const Vector6& weight)
    : CostTerm(variableRange(layout.momentumRate(0), 6), weight) {}

void MomentumRateCost::calc(CostData& data, const KnotPoint& point) const {
  for (int i = 0; i < 6; ++i) data.residual[i] = point.x[variables_[static_cast<size_t>(i)]];
}

}  // namespace momentum
