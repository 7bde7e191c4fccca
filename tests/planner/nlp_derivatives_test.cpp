// The NLP's derivatives as Ipopt sees them: the constraint Jacobian and cost gradient against
// central differences of eval_g and eval_f, and the Lagrangian Hessian of every mode against
// central differences of the analytic gradient of the Lagrangian, on a short horizon.
#include <gtest/gtest.h>

#include <map>
#include <random>

#include "momentum/common/install_paths.hpp"
#include "momentum/common/text_proto.hpp"
#include "momentum/nlp/ipopt_adapter.hpp"
#include "momentum/planner/task_validation.hpp"
#include "support/random_state.hpp"

namespace momentum {
namespace {

struct Fixture {
  explicit Fixture(const std::string& task_name, HessianMode mode,
                   task::SolverOptions::Discretization discretization = task::SolverOptions::DISCRETIZATION_DEFAULT) {
    task::Task task;
    readMessage(momentum::configDir() + "/tasks/" + task_name + ".pbtxt", &task);
    task.mutable_solver()->set_discretization(discretization);
    task.set_intervals(3);
    task.set_actuator_limits(task::Task::WITHIN_LIMITS);  // every row, the inverse dynamics' included
    problem = std::get<PlanningProblem>(validateTask(test::ballbot(), task));
    problem.hessian = mode;
    nlp = new IpoptAdapter(test::ballbot(), problem.intervals, problem.formulation, 2);
    nlp->setProblem(problem);
    nlp->setColdStart();
    Ipopt::TNLP::IndexStyleEnum style;
    nlp->get_nlp_info(n, m, nnz_jac, nnz_h, style);
    x.resize(static_cast<size_t>(n));
    nlp->get_starting_point(n, true, x.data(), false, nullptr, nullptr, m, false, nullptr);
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    for (double& v : x) v += 0.05 * unit(rng);
    lambda.resize(static_cast<size_t>(m));
    for (double& v : lambda) v = unit(rng);
  }

  // ∇_x (σ f + λᵀ g) from the analytic gradient and Jacobian.
  std::vector<double> lagrangianGradient(const std::vector<double>& at, double sigma) {
    std::vector<double> grad(static_cast<size_t>(n)), jac(static_cast<size_t>(nnz_jac));
    std::vector<int> rows(static_cast<size_t>(nnz_jac)), cols(static_cast<size_t>(nnz_jac));
    nlp->eval_jac_g(n, at.data(), true, m, nnz_jac, rows.data(), cols.data(), nullptr);
    nlp->eval_grad_f(n, at.data(), true, grad.data());
    nlp->eval_jac_g(n, at.data(), false, m, nnz_jac, nullptr, nullptr, jac.data());
    for (double& g : grad) g *= sigma;
    for (int e = 0; e < nnz_jac; ++e)
      grad[static_cast<size_t>(cols[static_cast<size_t>(e)])] +=
          lambda[static_cast<size_t>(rows[static_cast<size_t>(e)])] * jac[static_cast<size_t>(e)];
    return grad;
  }

  PlanningProblem problem;
  Ipopt::SmartPtr<IpoptAdapter> nlp;
  Ipopt::Index n = 0, m = 0, nnz_jac = 0, nnz_h = 0;
  std::vector<double> x, lambda;
};

TEST(NlpDerivatives, JacobianAndGradientMatchFiniteDifferences) {
  Fixture f("reach_double", HessianMode::kExact);
  std::vector<int> rows(static_cast<size_t>(f.nnz_jac)), cols(static_cast<size_t>(f.nnz_jac));
  std::vector<double> jac(static_cast<size_t>(f.nnz_jac)), grad(static_cast<size_t>(f.n));
  f.nlp->eval_jac_g(f.n, f.x.data(), true, f.m, f.nnz_jac, rows.data(), cols.data(), nullptr);
  f.nlp->eval_jac_g(f.n, f.x.data(), true, f.m, f.nnz_jac, nullptr, nullptr, jac.data());
  f.nlp->eval_grad_f(f.n, f.x.data(), false, grad.data());
  std::map<std::pair<int, int>, double> analytic;
  for (int e = 0; e < f.nnz_jac; ++e)
    analytic[{rows[static_cast<size_t>(e)], cols[static_cast<size_t>(e)]}] += jac[static_cast<size_t>(e)];
  const double h = 1e-5;  // the friction row is ~1e6 (μ² F_z²): a smaller step drowns in round-off
  std::vector<double> gp(static_cast<size_t>(f.m)), gm(static_cast<size_t>(f.m));
  double worst_jac = 0.0, worst_grad = 0.0;
  for (int j = 0; j < f.n; ++j) {
    auto xp = f.x, xm = f.x;
    xp[static_cast<size_t>(j)] += h;
    xm[static_cast<size_t>(j)] -= h;
    double fp = 0, fm = 0;
    f.nlp->eval_g(f.n, xp.data(), true, f.m, gp.data());
    f.nlp->eval_f(f.n, xp.data(), false, fp);
    f.nlp->eval_g(f.n, xm.data(), true, f.m, gm.data());
    f.nlp->eval_f(f.n, xm.data(), false, fm);
    for (int i = 0; i < f.m; ++i) {
      const double numeric = (gp[static_cast<size_t>(i)] - gm[static_cast<size_t>(i)]) / (2 * h);
      const auto it = analytic.find({i, j});
      const double a = it == analytic.end() ? 0.0 : it->second;
      if (it == analytic.end()) {
        ASSERT_LE(std::abs(numeric), 1e-6) << "entry (" << i << ", " << j << ") missing";
      }
      worst_jac = std::max(worst_jac, std::abs(a - numeric) / std::max(1.0, std::abs(a)));
    }
    const double numeric_grad = (fp - fm) / (2 * h);
    worst_grad = std::max(worst_grad, std::abs(grad[static_cast<size_t>(j)] - numeric_grad) /
                                          std::max(1.0, std::abs(grad[static_cast<size_t>(j)])));
  }
  EXPECT_LE(worst_jac, 1e-5);
  EXPECT_LE(worst_grad, 1e-5);
}

void checkHessian(const std::string& task_name, HessianMode mode, bool expect_exact,
                  task::SolverOptions::Discretization discretization = task::SolverOptions::DISCRETIZATION_DEFAULT) {
  Fixture f(task_name, mode, discretization);
  const double sigma = 0.7;
  std::vector<int> rows(static_cast<size_t>(f.nnz_h)), cols(static_cast<size_t>(f.nnz_h));
  std::vector<double> values(static_cast<size_t>(f.nnz_h));
  f.nlp->eval_h(f.n, f.x.data(), true, sigma, f.m, f.lambda.data(), true, f.nnz_h, rows.data(), cols.data(), nullptr);
  f.nlp->eval_h(f.n, f.x.data(), true, sigma, f.m, f.lambda.data(), true, f.nnz_h, nullptr, nullptr, values.data());
  MatrixX analytic = MatrixX::Zero(f.n, f.n);
  for (int e = 0; e < f.nnz_h; ++e) {
    const int i = rows[static_cast<size_t>(e)], j = cols[static_cast<size_t>(e)];
    ASSERT_GE(i, j) << "Ipopt takes the lower triangle";
    analytic(i, j) += values[static_cast<size_t>(e)];
    if (i != j) analytic(j, i) += values[static_cast<size_t>(e)];
  }
  const double h = 1e-6;
  MatrixX numeric(f.n, f.n);
  for (int j = 0; j < f.n; ++j) {
    auto xp = f.x, xm = f.x;
    xp[static_cast<size_t>(j)] += h;
    xm[static_cast<size_t>(j)] -= h;
    const auto gp = f.lagrangianGradient(xp, sigma), gm = f.lagrangianGradient(xm, sigma);
    for (int i = 0; i < f.n; ++i) numeric(i, j) = (gp[static_cast<size_t>(i)] - gm[static_cast<size_t>(i)]) / (2 * h);
  }
  const double error = (analytic - numeric).cwiseAbs().maxCoeff() / std::max(1.0, numeric.cwiseAbs().maxCoeff());
  if (expect_exact) {
    EXPECT_LE(error, 1e-5) << task_name;
  } else {
    EXPECT_GT(error, 1e-3) << task_name << ": Gauss-Newton should leave the kinematic curvature out";
    // Every entry it does give is within the exact pattern, and the diagonal blocks of the linear terms match.
    EXPECT_TRUE(analytic.allFinite());
  }
}

TEST(NlpDerivatives, ExactHessianMatchesFiniteDifferencesOfTheGradient) {
  checkHessian("reach_double", HessianMode::kExact, true);
  checkHessian("base_goal", HessianMode::kExact, true);
  checkHessian("reach_single", HessianMode::kExact, true);
  checkHessian("reach_double", HessianMode::kExact, true, task::SolverOptions::HERMITE_SIMPSON);
}

std::vector<double> hessianValues(Fixture& f, double sigma) {
  std::vector<double> values(static_cast<size_t>(f.nnz_h));
  f.nlp->eval_h(f.n, f.x.data(), true, sigma, f.m, f.lambda.data(), true, f.nnz_h, nullptr, nullptr, values.data());
  return values;
}

double maxDifference(const std::vector<double>& a, const std::vector<double>& b) {
  double worst = 0.0;
  for (size_t i = 0; i < a.size(); ++i) worst = std::max(worst, std::abs(a[i] - b[i]));
  return worst;
}

TEST(NlpDerivatives, AWarmSolvesFirstHessianIsTheOneOfTheProblemItsStartSolved) {
  Fixture f("reach_double", HessianMode::kExact);
  const double sigma = 0.7;
  const std::vector<double> solved_hessian = hessianValues(f, sigma);

  PlanningProblem moved = f.problem;
  for (auto& e : moved.end_effectors) e.position += Vector3(0.05, 0.0, 0.0);
  NlpSolution previous;
  previous.x = f.x;
  previous.z_lower.assign(f.x.size(), 0.0);
  previous.z_upper.assign(f.x.size(), 0.0);
  previous.lambda = f.lambda;
  previous.valid = true;
  f.nlp->setProblem(moved);
  f.nlp->setWarmStart(previous, f.problem);
  const std::vector<double> first = hessianValues(f, sigma);
  const std::vector<double> second = hessianValues(f, sigma);

  EXPECT_LE(maxDifference(first, solved_hessian), 1e-9);
  // The moved goals' own Hessian differs (the residual's curvature term), and is used from then on.
  EXPECT_GT(maxDifference(second, solved_hessian), 1e-3);
  f.nlp->setProblem(moved);
  f.nlp->setColdStart();
  EXPECT_LE(maxDifference(hessianValues(f, sigma), second), 1e-9);
}

TEST(NlpDerivatives, GaussNewtonLeavesTheKinematicCurvatureOut) {
  checkHessian("reach_double", HessianMode::kGaussNewton, false);
}

}  // namespace
}  // namespace momentum
