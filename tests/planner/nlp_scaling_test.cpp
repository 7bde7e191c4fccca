// The variable and row scaling Ipopt is given: on the paper's experiments, at the start and along a
// solved plan, every Jacobian row's largest scaled entry is within [1e-3, 100], where unscaled the
// friction row alone exceeds 1000; and the objective scaling follows Ipopt's gradient rule
// (with 300 for its 100).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "momentum/common/install_paths.hpp"
#include "momentum/common/text_proto.hpp"
#include "momentum/nlp/ipopt_adapter.hpp"
#include "momentum/nlp/scaling.hpp"
#include "momentum/planner/planner.hpp"
#include "momentum/planner/task_validation.hpp"
#include "support/random_state.hpp"

namespace momentum {
namespace {

struct RowSpread {
  double smallest = INFINITY, largest = 0.0;  // over rows, of each row's largest |entry|
};

// Each row's largest |∂g_i/∂x_j| · s_g,i / s_x,j at x.
RowSpread rowSpread(IpoptAdapter& nlp, const std::vector<double>& x, bool scaled) {
  Ipopt::Index n = 0, m = 0, nnz = 0, nnz_h = 0;
  Ipopt::TNLP::IndexStyleEnum style;
  nlp.get_nlp_info(n, m, nnz, nnz_h, style);
  std::vector<double> xs(static_cast<size_t>(n), 1.0), gs(static_cast<size_t>(m), 1.0),
      values(static_cast<size_t>(nnz));
  std::vector<int> rows(static_cast<size_t>(nnz)), cols(static_cast<size_t>(nnz));
  if (scaled) {
    double obj = 0.0;
    bool use_x = false, use_g = false;
    nlp.get_scaling_parameters(obj, use_x, n, xs.data(), use_g, m, gs.data());
    EXPECT_TRUE(use_x && use_g);
  }
  nlp.eval_jac_g(n, x.data(), true, m, nnz, rows.data(), cols.data(), nullptr);
  nlp.eval_jac_g(n, x.data(), true, m, nnz, nullptr, nullptr, values.data());
  std::vector<double> row_max(static_cast<size_t>(m), 0.0);
  // Not the self-collision rows (metres, scaled by 10 cm): their gradient goes through zero
  // wherever their closest pair is at a stationary distance, as the two shoulders' first links are
  // at the start (1.7e-7 m/rad), whatever the scaling.
  std::vector<bool> skip(static_cast<size_t>(m), false);
  const ConstraintSet& set = nlp.problem().constraints();
  for (const auto& term : set.terms()) {
    if (std::string(term->name()) != "self_collision") continue;
    for (int k = 0; k < nlp.layout().knots(); ++k) {
      for (int i = 0; i < term->rows(); ++i) skip[static_cast<size_t>(set.rows().row(term->block(), k) + i)] = true;
    }
  }
  for (int e = 0; e < nnz; ++e) {
    const auto i = static_cast<size_t>(rows[static_cast<size_t>(e)]),
               j = static_cast<size_t>(cols[static_cast<size_t>(e)]);
    if (!skip[i]) row_max[i] = std::max(row_max[i], std::abs(values[static_cast<size_t>(e)]) * gs[i] / xs[j]);
  }
  RowSpread spread;
  for (double v : row_max) {
    if (v == 0.0) continue;  // e.g. the friction row at zero force
    spread.smallest = std::min(spread.smallest, v);
    spread.largest = std::max(spread.largest, v);
  }
  return spread;
}

class NlpScaling : public ::testing::TestWithParam<const char*> {};

TEST_P(NlpScaling, RowsAreOfOrderOneAtTheStartAndAtTheSolution) {
  task::Task task;
  readMessage(momentum::configDir() + "/tasks/" + GetParam() + ".pbtxt", &task);
  task.set_intervals(10);
  task.mutable_solver()->set_time_budget(600.0);  // CPU seconds that hold under ASan on a loaded machine
  const PlanningProblem problem = std::get<PlanningProblem>(validateTask(test::ballbot(), task));
  Planner planner(test::ballbot(), 1);
  const plan::Plan plan = planner.plan(problem);
  ASSERT_EQ(plan.statistics().status(), plan::OK) << plan.statistics().message();

  Ipopt::SmartPtr<IpoptAdapter> nlp = new IpoptAdapter(test::ballbot(), problem.intervals, problem.formulation, 1);
  nlp->setProblem(problem);
  nlp->setColdStart();
  std::vector<double> start(static_cast<size_t>(nlp->layout().size()));
  nlp->get_starting_point(static_cast<int>(start.size()), true, start.data(), false, nullptr, nullptr, 0, false,
                          nullptr);
  // The Jacobian depends on q, q̇, F and r only, so the plan's knots give it at the solution.
  std::vector<double> solution(start.size());
  const VariableLayout& layout = nlp->layout();
  for (int k = 0; k < layout.knots(); ++k) {
    const auto& knot = plan.knots(k);
    for (int j = 0; j < layout.nq(); ++j) {
      solution[static_cast<size_t>(layout.q(k) + j)] = knot.q(j);
      solution[static_cast<size_t>(layout.qd(k) + j)] = knot.qd(j);
      solution[static_cast<size_t>(layout.qdd(k) + j)] = knot.qdd(j);
    }
    const double f[] = {knot.contact_force().x(), knot.contact_force().y(), knot.contact_force().z()};
    const double r[] = {knot.com().x(), knot.com().y(), knot.com().z()};
    for (int j = 0; j < 3; ++j) {
      solution[static_cast<size_t>(layout.force(k) + j)] = f[j];
      solution[static_cast<size_t>(layout.com(k) + j)] = r[j];
    }
  }
  for (const auto* x : {&start, &solution}) {
    const RowSpread scaled = rowSpread(*nlp, *x, true);
    const RowSpread unscaled = rowSpread(*nlp, *x, false);
    const char* where = x == &start ? "start" : "solution";
    EXPECT_GE(scaled.smallest, 1e-3) << where;
    EXPECT_LE(scaled.largest, 100.0) << where;
    // What the scaling is for: unscaled, the friction row alone is 2 μ² m g ≈ 1300.
    EXPECT_GT(unscaled.largest, 1000.0) << where;
  }
}

INSTANTIATE_TEST_SUITE_P(Experiments, NlpScaling, ::testing::Values("reach_single", "reach_double", "base_goal"));

TEST(ObjectiveScaling, FollowsIpoptsGradientRuleOnTheScaledVariables) {
  const double x_scaling[] = {1e-3, 1.0};
  const double steep[] = {0.5, 20.0};  // 0.5 / 1e-3 = 500 on the scaled variable
  EXPECT_NEAR(objectiveScaling(steep, x_scaling, 2), 300.0 / 500.0, 1e-12);
  const double gentle[] = {0.01, -250.0};
  EXPECT_EQ(objectiveScaling(gentle, x_scaling, 2), 1.0);
}

}  // namespace
}  // namespace momentum
