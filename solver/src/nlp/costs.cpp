#include "momentum/nlp/costs.hpp"

namespace momentum {
namespace {

Residual makeResidual(ResidualKind kind, std::vector<int> index, VectorX weight, int objective = -1) {
  Residual r;
  r.kind = kind;
  r.objective = objective;
  r.index = std::move(index);
  r.weight = std::move(weight);
  r.value = VectorX::Zero(r.weight.size());
  r.jacobian = MatrixX::Zero(r.weight.size(), static_cast<int>(r.index.size()));
  return r;
}

std::vector<int> range(int begin, int count) {
  std::vector<int> out;
  for (int i = 0; i < count; ++i) out.push_back(begin + i);
  return out;
}

// vec(p ⊗ q) as a 3 × 4 matrix acting on q's coefficients (x, y, z, w).
Eigen::Matrix<double, 3, 4> leftProductVector(const Eigen::Quaterniond& p) {
  Eigen::Matrix<double, 3, 4> m;
  m.leftCols<3>() = p.w() * Matrix3::Identity() + skew(p.vec());
  m.col(3) = p.vec();
  return m;
}

}  // namespace

TrajectoryCost::TrajectoryCost(const Model& model, const VariableLayout& layout, const PlanningProblem& problem)
    : model_(model), layout_(layout) {
  setProblem(problem);
}

void TrajectoryCost::setProblem(const PlanningProblem& problem) {
  problem_ = problem;
  residuals_.clear();
  const int nq = layout_.nq();
  const int base = layout_.knot(0);
  auto local = [&](int global) { return global - base; };
  for (size_t i = 0; i < problem.end_effectors.size(); ++i) {
    const auto& o = problem.end_effectors[i];
    if (o.position_weight.maxCoeff() > 0.0) {
      residuals_.push_back(makeResidual(ResidualKind::kEndEffectorPosition, range(local(layout_.q(0)), nq),
                                        o.position_weight, static_cast<int>(i)));
    }
    if (o.orientation && o.orientation_weight.maxCoeff() > 0.0) {
      residuals_.push_back(makeResidual(ResidualKind::kEndEffectorOrientation, range(local(layout_.q(0)), nq),
                                        o.orientation_weight, static_cast<int>(i)));
    }
  }
  if (problem.base_weight.maxCoeff() > 0.0) {
    residuals_.push_back(makeResidual(ResidualKind::kBasePosition, range(local(layout_.q(0)), 2), problem.base_weight));
  }
  if (problem.momentum_rate_weight.maxCoeff() > 0.0) {
    residuals_.push_back(makeResidual(ResidualKind::kMomentumRate, range(local(layout_.momentumRate(0)), 6),
                                      problem.momentum_rate_weight));
  }
  if (problem.com_weight > 0.0) {
    residuals_.push_back(
        makeResidual(ResidualKind::kComOverContact,
                     {local(layout_.com(0)), local(layout_.com(0)) + 1, local(layout_.q(0)), local(layout_.q(0)) + 1},
                     VectorX::Constant(2, problem.com_weight)));
  }
  if (problem.joint_acceleration_weight.size() > 0 && problem.joint_acceleration_weight.maxCoeff() > 0.0) {
    residuals_.push_back(makeResidual(ResidualKind::kJointAcceleration, range(local(layout_.qdd(0)), nq),
                                      problem.joint_acceleration_weight));
  }
  // The constant Jacobians of the terms that are linear in the variables.
  for (Residual& r : residuals_) {
    switch (r.kind) {
      case ResidualKind::kBasePosition:
      case ResidualKind::kMomentumRate:
      case ResidualKind::kJointAcceleration:
        r.jacobian.setIdentity();
        break;
      case ResidualKind::kComOverContact:
        r.jacobian << 1, 0, -1, 0, 0, 1, 0, -1;
        break;
      default:
        break;
    }
  }
}

void TrajectoryCost::evaluateKinematic(Residual& r, const KnotKinematics& kk) const {
  const auto& o = problem_.end_effectors[static_cast<size_t>(r.objective)];
  const auto e = static_cast<size_t>(o.end_effector);
  if (r.kind == ResidualKind::kEndEffectorPosition) {
    r.value = kk.data.frame_pose[static_cast<size_t>(model_.end_effectors[e].frame)].translation() - o.position;
    r.jacobian = kk.end_effector_jacobian[e].topRows<3>();
    return;
  }
  const Eigen::Quaterniond goal_inverse = o.orientation->conjugate();
  const Eigen::Quaterniond error = goal_inverse * kk.end_effector_quaternion[e];
  const double sign = error.w() >= 0.0 ? 2.0 : -2.0;
  r.value = sign * error.vec();
  r.jacobian.noalias() = sign * leftProductVector(goal_inverse) * kk.end_effector_quaternion_jacobian[e];
}

void TrajectoryCost::addKinematicGradient(const KnotKinematics& kk, int k, double scale, double* grad_q,
                                          std::vector<Residual>& workspace) const {
  for (Residual& r : workspace) {
    if (!isKinematic(r.kind)) continue;
    const double knot_scale = scale * knotWeight(r.kind, k);
    evaluateKinematic(r, kk);
    for (size_t a = 0; a < r.index.size(); ++a) {
      double v = 0.0;
      for (int i = 0; i < r.value.size(); ++i) v += r.weight[i] * r.value[i] * r.jacobian(i, static_cast<int>(a));
      grad_q[a] += 2.0 * knot_scale * v;
    }
  }
}

void TrajectoryCost::evaluateKnot(const double* x, const KnotEvaluator& eval, int k, std::vector<Residual>& out) const {
  const double* xk = x + layout_.knot(k);
  const KnotKinematics& kk = eval.knot(k);
  for (Residual& r : out) {
    switch (r.kind) {
      case ResidualKind::kEndEffectorPosition:
      case ResidualKind::kEndEffectorOrientation:
        evaluateKinematic(r, kk);
        break;
      case ResidualKind::kBasePosition:
        r.value << xk[r.index[0]] - problem_.base_goal.x(), xk[r.index[1]] - problem_.base_goal.y();
        break;
      case ResidualKind::kMomentumRate:
      case ResidualKind::kJointAcceleration:
        for (int i = 0; i < r.value.size(); ++i) r.value[i] = xk[r.index[static_cast<size_t>(i)]];
        break;
      case ResidualKind::kComOverContact:
        r.value << xk[r.index[0]] - xk[r.index[2]], xk[r.index[1]] - xk[r.index[3]];
        break;
    }
  }
}

double TrajectoryCost::value(const double* x, const KnotEvaluator& eval) {
  double total = 0.0;
  for (int k = 0; k < layout_.knots(); ++k) {
    evaluateKnot(x, eval, k, residuals_);
    for (const Residual& r : residuals_) total += knotWeight(r.kind, k) * r.weight.dot(r.value.cwiseAbs2());
  }
  return total;
}

void TrajectoryCost::gradient(const double* x, const KnotEvaluator& eval, double* grad) {
  std::fill(grad, grad + layout_.size(), 0.0);
  for (int k = 0; k < layout_.knots(); ++k) {
    evaluateKnot(x, eval, k, residuals_);
    double* gk = grad + layout_.knot(k);
    for (const Residual& r : residuals_) {
      for (size_t a = 0; a < r.index.size(); ++a) {
        double v = 0.0;
        for (int i = 0; i < r.value.size(); ++i) v += r.weight[i] * r.value[i] * r.jacobian(i, static_cast<int>(a));
        gk[r.index[a]] += 2.0 * knotWeight(r.kind, k) * v;
      }
    }
  }
}

}  // namespace momentum
