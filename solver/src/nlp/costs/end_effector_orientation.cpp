#include "momentum/nlp/costs/end_effector_orientation.hpp"

namespace momentum {
namespace {

// vec(p ⊗ q) as a 3 × 4 matrix acting on q's coefficients (x, y, z, w).
Eigen::Matrix<double, 3, 4> leftProductVector(const Eigen::Quaterniond& p) {
  Eigen::Matrix<double, 3, 4> m;
  m.leftCols<3>() = p.w() * Matrix3::Identity() + skew(p.vec());
  m.col(3) = p.vec();
  return m;
}

}  // namespace

std::unique_ptr<CostTerm> EndEffectorOrientationCost::make(const Model&, const VariableLayout& layout,
                                                           const PlanningProblem& problem, int objective) {
  const auto& o = problem.end_effectors[static_cast<size_t>(objective)];
  if (!o.orientation || !(o.orientation_weight.maxCoeff() > 0.0)) return nullptr;
  return std::make_unique<EndEffectorOrientationCost>(layout, o.end_effector, *o.orientation, o.orientation_weight);
}

void EndEffectorOrientationCost::enable(const Model&, PlanningProblem& problem, int objective) {
  auto& o = problem.end_effectors[static_cast<size_t>(objective)];
  if (!o.orientation) o.orientation = Eigen::Quaterniond::Identity();
  o.orientation_weight.setOnes();
}

EndEffectorOrientationCost::EndEffectorOrientationCost(const VariableLayout& layout, int end_effector,
                                                       const Eigen::Quaterniond& goal, const Vector3& weight)
    : CostTerm(variableRange(layout.q(0), layout.nq()), weight),
      end_effector_(end_effector),
      goal_inverse_(goal.conjugate()) {}

double EndEffectorOrientationCost::sign(const KnotPoint& point) const {
  const Eigen::Quaterniond error =
      goal_inverse_ * point.kinematics.end_effector_quaternion[static_cast<size_t>(end_effector_)];
  return error.w() >= 0.0 ? 2.0 : -2.0;
}

void EndEffectorOrientationCost::calc(CostData& data, const KnotPoint& point) const {
  const Eigen::Quaterniond error =
      goal_inverse_ * point.kinematics.end_effector_quaternion[static_cast<size_t>(end_effector_)];
  data.residual = sign(point) * error.vec();
}

void EndEffectorOrientationCost::calcDiff(CostData& data, const KnotPoint& point) const {
  data.jacobian.noalias() = sign(point) * leftProductVector(goal_inverse_) *
                            point.kinematics.end_effector_quaternion_jacobian[static_cast<size_t>(end_effector_)];
}

}  // namespace momentum
