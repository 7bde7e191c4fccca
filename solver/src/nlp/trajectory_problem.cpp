#include "momentum/nlp/trajectory_problem.hpp"

#include <algorithm>
#include <cmath>

#include "momentum/algorithms/centroidal.hpp"
#include "momentum/nlp/cost_terms.hpp"

namespace momentum {
namespace {

double finiteOr(double v, double fallback) { return std::isfinite(v) ? v : fallback; }

}  // namespace

TrajectoryProblem::TrajectoryProblem(const Model& model, int intervals, const Formulation& formulation, int threads)
    : model_(model),
      layout_(model.nq(), intervals + 1, formulation.discretization == Discretization::kHermiteSimpson),
      evaluator_(model, intervals + 1, threads, fullModelMomentumAtKnots(formulation.discretization),
                 formulation.actuator_limits, formulation.discretization == Discretization::kHermiteSimpson),
      constraints_(model, layout_, formulation, evaluator_),
      hessian_(model, layout_, constraints_, evaluator_),
      cost_(layout_),
      predictor_(layout_),
      typical_(model),
      zero_(static_cast<size_t>(layout_.size()), 0.0),
      scaling_x_(static_cast<size_t>(layout_.size()), 0.0),
      scaling_gradient_(static_cast<size_t>(layout_.size()), 0.0) {}

void TrajectoryProblem::setProblem(const PlanningProblem& problem) {
  problem_ = problem;
  evaluator_.setIntervalLength(problem.dt);
  cost_.setTerms(makeCostTerms(model_, layout_, problem), problem.dt, problem.terminal_weight,
                 problem.joint_jerk_weight);
  cost_data_ = cost_.createData();
  hessian_.setCost(cost_, false);
  constraints_.setProblem(problem);
}

void TrajectoryProblem::setPredictor(const PlanningProblem& solved) {
  predictor_.setTerms(makeCostTerms(model_, layout_, solved), solved.dt, solved.terminal_weight,
                      solved.joint_jerk_weight);
  hessian_.setCost(predictor_, true);
}

void TrajectoryProblem::bounds(double* x_l, double* x_u, double* g_l, double* g_u) const {
  const int nq = layout_.nq();
  const Limits& lim = model_.limits;
  std::fill(x_l, x_l + layout_.size(), -kIpoptInfinity);
  std::fill(x_u, x_u + layout_.size(), kIpoptInfinity);
  for (int k = 0; k < layout_.knots(); ++k) {
    for (int j = 0; j < nq; ++j) {
      x_l[layout_.q(k) + j] = finiteOr(lim.q_lower[j], -kIpoptInfinity);
      x_u[layout_.q(k) + j] = finiteOr(lim.q_upper[j], kIpoptInfinity);
      x_l[layout_.qd(k) + j] = finiteOr(-lim.qd_max[j], -kIpoptInfinity);
      x_u[layout_.qd(k) + j] = finiteOr(lim.qd_max[j], kIpoptInfinity);
      x_l[layout_.qdd(k) + j] = finiteOr(-lim.qdd_max[j], -kIpoptInfinity);
      x_u[layout_.qdd(k) + j] = finiteOr(lim.qdd_max[j], kIpoptInfinity);
    }
    x_l[layout_.force(k) + 2] = 0.0;  // unilateral contact
  }
  // (21) initial state, including the COM velocity it implies.
  Data data(model_);
  computeCentroidal(model_, data, problem_.q0, problem_.qd0);
  for (int j = 0; j < nq; ++j) {
    x_l[layout_.q(0) + j] = x_u[layout_.q(0) + j] = problem_.q0[j];
    x_l[layout_.qd(0) + j] = x_u[layout_.qd(0) + j] = problem_.qd0[j];
  }
  // q̈ is no state: the paper fixes it to the task's, but with ḣ[0] = A q̈[0] + Ȧ q̇[0] tied, a
  // measured state that is not exactly balanced would leave the first knot's balance rows with no
  // free variable. The cubic scheme chooses q̈[0] (starting from the task's).
  if (constraints_.discretization() == Discretization::kBackwardEuler) {
    for (int j = 0; j < nq; ++j) x_l[layout_.qdd(0) + j] = x_u[layout_.qdd(0) + j] = problem_.qdd0[j];
  }
  const int last = layout_.knots() - 1;
  if (fullModelMomentumAtKnots(constraints_.discretization())) {
    // At rest: with h = A(q) q̇ and ḣ = A q̈ + Ȧ q̇ tied at every knot, h[N] = ḣ[N] = 0 follow (bounding
    // them as well would leave their rows with no free variable), and so does ṙ[0].
    for (int j = 0; j < nq; ++j) {
      x_l[layout_.qd(last) + j] = x_u[layout_.qd(last) + j] = 0.0;
      x_l[layout_.qdd(last) + j] = x_u[layout_.qdd(last) + j] = 0.0;
    }
  } else {
    for (int j = 0; j < 3; ++j) {
      x_l[layout_.comVelocity(0) + j] = x_u[layout_.comVelocity(0) + j] = data.momentum[j] / model_.total_mass;
    }
    // (22) balanced at the end.
    for (int j = 0; j < 6; ++j) {
      x_l[layout_.momentum(last) + j] = x_u[layout_.momentum(last) + j] = 0.0;
      x_l[layout_.momentumRate(last) + j] = x_u[layout_.momentumRate(last) + j] = 0.0;
    }
  }
  constraints_.bounds(g_l, g_u);
}

double TrajectoryProblem::scaling(double* x_scaling, double* g_scaling) {
  variableScaling(typical_, layout_, x_scaling);
  constraints_.rowScaling(typical_, g_scaling);
  // At the held-still start whether the solve is cold or warm: the objective's scale follows the
  // task, and a warm start's multipliers keep the scale they were computed in.
  heldStill(scaling_x_.data());
  evaluator_.evaluate(layout_, scaling_x_.data());
  cost_.gradient(scaling_x_.data(), evaluator_, cost_data_, scaling_gradient_.data());
  return objectiveScaling(scaling_gradient_.data(), x_scaling, layout_.size());
}

void TrajectoryProblem::heldStill(double* x) const {
  Data data(model_);
  computeCentroidal(model_, data, problem_.q0, problem_.qd0);
  const int nq = layout_.nq();
  for (int k = 0; k < layout_.knots(); ++k) {
    double* xk = x + layout_.knot(k);
    std::fill(xk, xk + layout_.perKnot(), 0.0);
    Eigen::Map<VectorX>(x + layout_.q(k), nq) = problem_.q0;
    Eigen::Map<Vector3>(x + layout_.com(k)) = data.com;
    x[layout_.force(k) + 2] = model_.total_mass * model_.gravity;
  }
  Eigen::Map<VectorX>(x + layout_.qd(0), nq) = problem_.qd0;
  Eigen::Map<VectorX>(x + layout_.qdd(0), nq) = problem_.qdd0;
  Eigen::Map<Vector3>(x + layout_.comVelocity(0)) = data.momentum.head<3>() / model_.total_mass;
  Eigen::Map<Vector6>(x + layout_.momentum(0)) = data.momentum;
}

void TrajectoryProblem::evaluate(const double* x) { evaluator_.evaluate(layout_, x); }

double TrajectoryProblem::cost(const double* x) { return cost_.value(x, evaluator_, cost_data_); }

void TrajectoryProblem::costGradient(const double* x, double* grad) { cost_.gradient(x, evaluator_, cost_data_, grad); }

void TrajectoryProblem::constraintValues(const double* x, double* g) const {
  constraints_.values(TermContext{model_, layout_, x, evaluator_}, g);
}

void TrajectoryProblem::jacobianStructure(int* rows, int* cols) const {
  constraints_.jacobianStructure(TermContext{model_, layout_, zero_.data(), evaluator_}, rows, cols);
}

void TrajectoryProblem::jacobianValues(const double* x, double* values) {
  evaluator_.evaluateDerivatives(layout_, x);
  constraints_.jacobianValues(TermContext{model_, layout_, x, evaluator_}, values);
}

bool TrajectoryProblem::hessianValues(const double* x, double sigma, const double* lambda, bool predictor,
                                      double* values) {
  // The rows through the inverse dynamics need its derivatives at x (computed once per x).
  if (lambda != nullptr) evaluator_.evaluateDerivatives(layout_, x);
  return hessian_.values(x, sigma, lambda, predictor ? predictor_ : cost_, predictor, problem_.hessian, values);
}

}  // namespace momentum
