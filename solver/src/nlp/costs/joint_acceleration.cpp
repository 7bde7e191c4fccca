#include "momentum/nlp/costs/joint_acceleration.hpp"

namespace momentum {

std::unique_ptr<CostTerm> JointAccelerationCost::make(const Model&, const VariableLayout& layout,
                                                      const PlanningProblem& problem) {
  const VectorX& w = problem.joint_acceleration_weight;
  if (w.size() == 0 || !(w.maxCoeff() > 0.0)) return nullptr;
  return std::make_unique<JointAccelerationCost>(layout, w);
}

void JointAccelerationCost::enable(const Model& model, PlanningProblem& problem) {
  problem.joint_acceleration_weight = VectorX::Ones(model.nq());
}

JointAccelerationCost::JointAccelerationCost(const VariableLayout& layout, const VectorX& weight)
    : CostTerm(variableRange(layout.qdd(0), layout.nq()), weight) {}

void JointAccelerationCost::calc(CostData& data, const KnotPoint& point) const {
  for (int i = 0; i < data.residual.size(); ++i) data.residual[i] = point.x[variables_[static_cast<size_t>(i)]];
}

}  // namespace momentum
