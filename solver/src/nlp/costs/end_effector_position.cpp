#include "momentum/nlp/costs/end_effector_position.hpp"

namespace momentum {

std::unique_ptr<CostTerm> EndEffectorPositionCost::make(const Model& model, const VariableLayout& layout,
                                                        const PlanningProblem& problem, int objective) {
  const auto& o = problem.end_effectors[static_cast<size_t>(objective)];
  if (!(o.position_weight.maxCoeff() > 0.0)) return nullptr;
  return std::make_unique<EndEffectorPositionCost>(layout, o.end_effector,
                                                   model.end_effectors[static_cast<size_t>(o.end_effector)].frame,
                                                   o.position, o.position_weight);
}

void EndEffectorPositionCost::enable(const Model&, PlanningProblem& problem, int objective) {
  problem.end_effectors[static_cast<size_t>(objective)].position_weight.setOnes();
}

EndEffectorPositionCost::EndEffectorPositionCost(const VariableLayout& layout, int end_effector, int frame,
                                                 const Vector3& goal, const Vector3& weight)
    : CostTerm(variableRange(layout.q(0), layout.nq()), weight),
      end_effector_(end_effector),
      frame_(frame),
      goal_(goal) {}

void EndEffectorPositionCost::calc(CostData& data, const KnotPoint& point) const {
  data.residual = point.kinematics.data.frame_pose[static_cast<size_t>(frame_)].translation() - goal_;
}

void EndEffectorPositionCost::calcDiff(CostData& data, const KnotPoint& point) const {
  data.jacobian = point.kinematics.end_effector_jacobian[static_cast<size_t>(end_effector_)].topRows<3>();
}

}  // namespace momentum
