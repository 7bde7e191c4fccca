#include "momentum/nlp/costs/com_over_contact.hpp"

namespace momentum {

std::unique_ptr<CostTerm> ComOverContactCost::make(const Model&, const VariableLayout& layout,
                                                   const PlanningProblem& problem) {
  if (!(problem.com_weight > 0.0)) return nullptr;
  return std::make_unique<ComOverContactCost>(layout, problem.com_weight);
}

// Variables (r_x, r_y, p_x, p_y).
void ComOverContactCost::enable(const Model&, PlanningProblem& problem) { problem.com_weight = 1.0; }

ComOverContactCost::ComOverContactCost(const VariableLayout& layout, double weight)
    : CostTerm({layout.com(0), layout.com(0) + 1, layout.q(0) + kBallX, layout.q(0) + kBallY},
               VectorX::Constant(2, weight)) {}

CostData ComOverContactCost::createData() const {
  CostData data = CostTerm::createData();
  data.jacobian << 1, 0, -1, 0, 0, 1, 0, -1;
  return data;
}

void ComOverContactCost::calc(CostData& data, const KnotPoint& point) const {
  const double* x = point.x;
  data.residual << x[variables_[0]] - x[variables_[2]], x[variables_[1]] - x[variables_[3]];
}

}  // namespace momentum
