// Every cost and constraint term on its own, against central differences of its own values, at a
// random iterate on a two-knot horizon (Crocoddyl's per-residual tests): a failure names the term.
// Cost terms: the Jacobian of the residual, and that it depends on no variable it does not list.
// Constraint terms: the Jacobian (every entry, and no entry left out), the curvature it states
// (addHessian), and for rows through the kinematic model the gradient the exact Hessian differences.
#include <gtest/gtest.h>

#include <map>
#include <random>

#include "momentum/nlp/constraint_set.hpp"
#include "momentum/nlp/cost_sum.hpp"
#include "momentum/nlp/cost_terms.hpp"
#include "momentum/nlp/lagrangian_hessian.hpp"
#include "support/random_state.hpp"

namespace momentum {
namespace {

constexpr int kKnots = 2;
// The friction row is ~1e6 N² (μ² F_z²): a smaller step drowns its differences in round-off.
constexpr double kStep = 1e-5;

struct Fixture {
  explicit Fixture(bool midpoints = false)
      : layout(test::ballbot().nq(), kKnots, midpoints), eval(test::ballbot(), kKnots, 1, true, true, midpoints) {
    const Model& model = test::ballbot();
    std::mt19937 rng(17);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    x.resize(static_cast<size_t>(layout.size()));
    for (double& v : x) v = unit(rng);
    for (int k = 0; k < kKnots; ++k) {
      const auto s = test::randomState(model, rng);
      Eigen::Map<VectorX>(x.data() + layout.q(k), model.nq()) = s.q;
      Eigen::Map<VectorX>(x.data() + layout.qd(k), model.nq()) = s.qd;
      x[static_cast<size_t>(layout.force(k) + 2)] = 900.0 + 100.0 * unit(rng);
    }
    eval.evaluate(layout, x.data());
  }
  // with_derivatives: for calcDiff (the inverse dynamics' derivatives are computed on demand).
  TermContext context(const std::vector<double>& at, bool with_derivatives = false) {
    eval.evaluate(layout, at.data());
    if (with_derivatives) eval.evaluateDerivatives(layout, at.data());
    return TermContext{test::ballbot(), layout, at.data(), eval};
  }
  // The iterate with variable j moved by `step`.
  std::vector<double> moved(int j, double step) const {
    auto out = x;
    out[static_cast<size_t>(j)] += step;
    return out;
  }

  VariableLayout layout;
  KnotEvaluator eval;
  std::vector<double> x;
};

// Every registered cost term (everyCostTermProblem), with goals and weights away from the defaults.
PlanningProblem everyTerm(const Model& model) {
  PlanningProblem p = everyCostTermProblem(model);
  for (size_t e = 0; e < p.end_effectors.size(); ++e) {
    auto& o = p.end_effectors[e];
    o.position = Vector3(0.3, -0.2 + 0.4 * static_cast<double>(e), 1.1);
    o.position_weight = Vector3(1.0, 2.0, 3.0);
    o.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(0.4, Vector3(1, 2, 3).normalized()));
    o.orientation_weight = Vector3(0.5, 1.0, 1.5);
  }
  p.base_goal = Eigen::Vector2d(0.4, -0.3);
  p.dt = 0.1;
  p.friction_coefficient = 0.8;
  return p;
}

TEST(NlpTerms, EveryCostTermsJacobianMatchesFiniteDifferences) {
  Fixture f;
  const Model& model = test::ballbot();
  const CostTerms terms = makeCostTerms(model, f.layout, everyTerm(model));
  ASSERT_EQ(terms.size(), makeEveryCostTerm(model, f.layout).size()) << "the test problem has every term";
  const int k = 1;
  for (const auto& term : terms) {
    CostData data = term->createData(), plus = term->createData(), minus = term->createData();
    const KnotPoint at{f.x.data() + f.layout.knot(k), f.eval.knot(k), k};
    term->calc(data, at);
    term->calcDiff(data, at);
    const auto& vars = term->variables();
    for (int local = 0; local < f.layout.perKnot(); ++local) {
      const int j = f.layout.knot(k) + local;
      const auto xp = f.moved(j, kStep), xm = f.moved(j, -kStep);
      f.eval.evaluate(f.layout, xp.data());
      term->calc(plus, KnotPoint{xp.data() + f.layout.knot(k), f.eval.knot(k), k});
      f.eval.evaluate(f.layout, xm.data());
      term->calc(minus, KnotPoint{xm.data() + f.layout.knot(k), f.eval.knot(k), k});
      const VectorX numeric = (plus.residual - minus.residual) / (2 * kStep);
      const auto it = std::find(vars.begin(), vars.end(), local);
      if (it == vars.end()) {
        EXPECT_LE(numeric.cwiseAbs().maxCoeff(), 1e-7)
            << term->name() << ": depends on knot variable " << local << ", which it does not list";
        continue;
      }
      const VectorX analytic = data.jacobian.col(static_cast<int>(it - vars.begin()));
      EXPECT_LE(test::relativeError(analytic, numeric), 1e-6) << term->name() << ": column of knot variable " << local;
    }
    f.eval.evaluate(f.layout, f.x.data());
  }
}

// ∇_x (λᵀ g) of one term's rows at k, from its own Jacobian.
std::vector<double> lagrangianGradient(Fixture& f, const ConstraintTerm& term, int k, const std::vector<double>& at,
                                       const std::vector<double>& lambda) {
  std::vector<double> grad(at.size(), 0.0);
  term.calcDiff(f.context(at), k,
                [&](int i, int j, double v) { grad[static_cast<size_t>(j)] += lambda[static_cast<size_t>(i)] * v; });
  return grad;
}

class NlpConstraintTerms : public ::testing::TestWithParam<Discretization> {};

TEST_P(NlpConstraintTerms, EveryConstraintTermsDerivativesMatchFiniteDifferences) {
  Fixture f(GetParam() == Discretization::kHermiteSimpson);
  const Model& model = test::ballbot();
  const ConstraintSet set(model, f.layout, Formulation{GetParam(), true}, f.eval);
  const PlanningProblem problem = everyTerm(model);
  std::mt19937 rng(23);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const int k = 1;  // a knot term at knot 1, an interval term between knots 0 and 1
  const int nq = f.layout.nq();
  for (const auto& owned : set.terms()) {
    ConstraintTerm& term = *owned;
    term.setProblem(problem);
    const int rows = term.rows();
    std::vector<double> lambda(static_cast<size_t>(rows));
    for (double& v : lambda) v = unit(rng);

    // Jacobian: every emitted entry, and nothing left out.
    std::map<std::pair<int, int>, double> analytic;
    term.calcDiff(f.context(f.x, true), k, [&](int i, int j, double v) { analytic[{i, j}] += v; });
    std::vector<double> gp(static_cast<size_t>(rows)), gm(static_cast<size_t>(rows));
    for (int j = 0; j < f.layout.size(); ++j) {
      term.calc(f.context(f.moved(j, kStep)), k, gp.data());
      term.calc(f.context(f.moved(j, -kStep)), k, gm.data());
      for (int i = 0; i < rows; ++i) {
        const double numeric = (gp[static_cast<size_t>(i)] - gm[static_cast<size_t>(i)]) / (2 * kStep);
        const auto it = analytic.find({i, j});
        if (it == analytic.end()) {
          EXPECT_LE(std::abs(numeric), 1e-5)
              << term.name() << ": entry (row " << i << ", variable " << j << ") missing";
        } else {
          EXPECT_LE(std::abs(it->second - numeric) / std::max(1.0, std::abs(numeric)), 1e-5)
              << term.name() << ": entry (row " << i << ", variable " << j << ")";
        }
      }
    }

    // The curvature the term states, against differences of λᵀ J; the (q, q̇) × q blocks of a
    // kinematic term come from differencing its kinematic gradient, checked below.
    MatrixX stated = MatrixX::Zero(f.layout.size(), f.layout.size());
    term.addHessian(f.context(f.x), k, lambda.data(), [&](int i, int j, double v) {
      ASSERT_GE(i, j) << term.name() << ": Ipopt takes the lower triangle";
      stated(i, j) += v;
      if (i != j) stated(j, i) += v;
    });
    const int q = f.layout.q(k), qd = f.layout.qd(k), qdd = f.layout.qdd(k);
    auto in_kinematic_block = [&](int i, int j) {
      auto kin = [&](int v) {
        return (v >= q && v < q + nq) || (v >= qd && v < qd + nq) ||
               (term.throughAcceleration() && v >= qdd && v < qdd + nq);
      };
      return term.kinematic() && kin(i) && kin(j);
    };
    if (term.curvatureOmitted()) continue;  // Gauss-Newton on these rows (its Jacobian is checked above)
    // Rows at a midpoint: their curvature is the Hessian's midpoint blocks, checked with the whole
    // Hessian (nlp_derivatives_test, Hermite–Simpson).
    if (term.atMidpoint()) continue;
    for (int j = 0; j < f.layout.size(); ++j) {
      const auto plus = lagrangianGradient(f, term, k, f.moved(j, kStep), lambda);
      const auto minus = lagrangianGradient(f, term, k, f.moved(j, -kStep), lambda);
      for (int i = 0; i < f.layout.size(); ++i) {
        if (in_kinematic_block(i, j)) continue;
        const double numeric = (plus[static_cast<size_t>(i)] - minus[static_cast<size_t>(i)]) / (2 * kStep);
        EXPECT_LE(std::abs(stated(i, j) - numeric), 1e-5 * std::max(1.0, std::abs(numeric)))
            << term.name() << ": Hessian entry (" << i << ", " << j << ")";
      }
    }

    // A kinematic term's gradient over (q, q̇, q̈) is its rows' λᵀ J there.
    if (term.kinematic()) {
      ASSERT_FALSE(term.perInterval()) << term.name();
      std::vector<double> grad(static_cast<size_t>(3 * nq), 0.0);
      f.context(f.x);
      term.addKinematicGradient(f.eval.knot(k), lambda.data(), grad.data());
      const auto full = lagrangianGradient(f, term, k, f.x, lambda);
      for (int j = 0; j < nq; ++j) {
        EXPECT_NEAR(grad[static_cast<size_t>(j)], full[static_cast<size_t>(q + j)], 1e-10)
            << term.name() << ": ∂/∂q_" << j;
        EXPECT_NEAR(grad[static_cast<size_t>(nq + j)], full[static_cast<size_t>(qd + j)], 1e-10)
            << term.name() << ": ∂/∂q̇_" << j;
        EXPECT_NEAR(grad[static_cast<size_t>(2 * nq + j)],
                    term.throughAcceleration() ? full[static_cast<size_t>(qdd + j)] : 0.0, 1e-10)
            << term.name() << ": ∂/∂q̈_" << j;
      }
    }
  }
}

INSTANTIATE_TEST_SUITE_P(EveryDiscretization, NlpConstraintTerms,
                         ::testing::Values(Discretization::kCubic, Discretization::kBackwardEuler,
                                           Discretization::kHermiteSimpson),
                         [](const auto& p) {
                           return p.param == Discretization::kCubic           ? "cubic"
                                  : p.param == Discretization::kBackwardEuler ? "backward_euler"
                                                                              : "hermite_simpson";
                         });

// A term that couples q̈_0 with F_x at one knot: nothing else in the formulation does, so the
// Hessian's sparsity has no slot for it.
class OutsideThePatternCost final : public CostTerm {
 public:
  explicit OutsideThePatternCost(const VariableLayout& layout)
      : CostTerm({layout.qdd(0), layout.force(0)}, VectorX::Ones(1)) {}
  const char* name() const override { return "outside_the_pattern"; }
  CostData createData() const override {
    CostData d = CostTerm::createData();
    d.jacobian << 1.0, 1.0;
    return d;
  }
  void calc(CostData& d, const KnotPoint& p) const override { d.residual[0] = p.x[variables_[0]] + p.x[variables_[1]]; }
};

TEST(NlpTerms, AHessianEntryOutsideTheSparsityIsRefusedAndWritesNoOtherSlot) {
  Fixture f;
  const Model& model = test::ballbot();
  const ConstraintSet set(model, f.layout, Formulation{}, f.eval);
  LagrangianHessian hessian(model, f.layout, set, f.eval);
  ASSERT_LT(hessian.slot(f.layout.force(0), f.layout.qdd(0)), 0) << "the test needs an entry outside the sparsity";

  CostSum inside(f.layout), outside(f.layout);
  inside.setTerms(makeCostTerms(model, f.layout, everyTerm(model)), 0.1, 1.0);
  CostTerms terms = makeCostTerms(model, f.layout, everyTerm(model));
  terms.push_back(std::make_unique<OutsideThePatternCost>(f.layout));
  outside.setTerms(std::move(terms), 0.1, 1.0);

  std::vector<double> expected(static_cast<size_t>(hessian.nonZeros())), got(expected.size());
  hessian.setCost(inside, false);
  f.eval.evaluate(f.layout, f.x.data());
  EXPECT_TRUE(hessian.values(f.x.data(), 1.0, nullptr, inside, false, HessianMode::kGaussNewton, expected.data()));
  hessian.setCost(outside, false);
  EXPECT_FALSE(hessian.values(f.x.data(), 1.0, nullptr, outside, false, HessianMode::kGaussNewton, got.data()));
  // The diagonal entries (q̈_0, q̈_0) and (F_x, F_x) of the extra term are in the pattern; only
  // they may differ.
  const int a = hessian.slot(f.layout.qdd(0), f.layout.qdd(0)), b = hessian.slot(f.layout.force(0), f.layout.force(0));
  for (int s = 0; s < static_cast<int>(got.size()); ++s) {
    const int slot_in_knot = s % hessian.blockSize();
    if (s < kKnots * hessian.blockSize() && (slot_in_knot == a || slot_in_knot == b)) continue;
    EXPECT_EQ(got[static_cast<size_t>(s)], expected[static_cast<size_t>(s)]) << "slot " << s << " was written";
  }
}

}  // namespace
}  // namespace momentum
