#include "momentum/nlp/constraint_set.hpp"

#include <algorithm>

#include "momentum/nlp/constraints/actuator_limits.hpp"
#include "momentum/nlp/constraints/centroidal_dynamics.hpp"
#include "momentum/nlp/constraints/com_dynamics.hpp"
#include "momentum/nlp/constraints/com_position.hpp"
#include "momentum/nlp/constraints/friction_cone.hpp"
#include "momentum/nlp/constraints/integration_step.hpp"
#include "momentum/nlp/constraints/linear_momentum.hpp"
#include "momentum/nlp/constraints/midpoint_balance.hpp"
#include "momentum/nlp/constraints/momentum.hpp"
#include "momentum/nlp/constraints/momentum_rate.hpp"
#include "momentum/nlp/constraints/self_collision.hpp"

namespace momentum {
namespace {

// The paper's: (12)-(14) backward Euler, (15) the COM by the trapezoid. (11) ties the linear
// momentum to the COM velocity ṙ, so (16) ṙ[k] − ṙ[k−1] = r̈[k] dt follows from (9), (10), (11) and
// (14); stating it again would make the constraint Jacobian rank-deficient.
void addBackwardEulerSteps(const VariableLayout& layout, ConstraintTerms& terms) {
  const int nq = layout.nq();
  terms.push_back(std::make_unique<IntegrationStepConstraint>(
      "joint_position_step", layout, layout.q(0), nq, std::vector<StepPart>{{layout.qd(0), false, 1.0, 1}}));  // (12)
  terms.push_back(std::make_unique<IntegrationStepConstraint>(
      "joint_velocity_step", layout, layout.qd(0), nq, std::vector<StepPart>{{layout.qdd(0), false, 1.0, 1}}));  // (13)
  terms.push_back(std::make_unique<IntegrationStepConstraint>(
      "momentum_step", layout, layout.momentum(0), 6,
      std::vector<StepPart>{{layout.momentumRate(0), false, 1.0, 1}}));  // (14)
  terms.push_back(std::make_unique<IntegrationStepConstraint>(
      "com_trapezoid", layout, layout.com(0), 3,
      std::vector<StepPart>{{layout.comVelocity(0), true, 0.5, 1}, {layout.comVelocity(0), false, 0.5, 1}}));  // (15)
}

// q a C² cubic spline: with q̈ linear over the interval, q̇[k] = q̇[k−1] + dt/2 (q̈[k−1] + q̈[k]) and
// q[k] = q[k−1] + dt q̇[k−1] + dt²/6 (2 q̈[k−1] + q̈[k]) exactly. h = A(q) q̇ (all six rows) and
// ḣ = A q̈ + Ȧ q̇ at each knot are the robot's own; with (17) and (11)'s m ṙ = h_linear the COM, its
// velocity and (by (9), (10)) its acceleration are too, so no step of r or h is stated.
void addCubicSteps(const VariableLayout& layout, ConstraintTerms& terms) {
  const int nq = layout.nq();
  terms.push_back(std::make_unique<IntegrationStepConstraint>(
      "joint_position_step", layout, layout.q(0), nq,
      std::vector<StepPart>{
          {layout.qd(0), true, 1.0, 1}, {layout.qdd(0), true, 1.0 / 3.0, 2}, {layout.qdd(0), false, 1.0 / 6.0, 2}}));
  terms.push_back(std::make_unique<IntegrationStepConstraint>(
      "joint_velocity_step", layout, layout.qd(0), nq,
      std::vector<StepPart>{{layout.qdd(0), true, 0.5, 1}, {layout.qdd(0), false, 0.5, 1}}));
}

// Hermite–Simpson: q̈ quadratic over the interval through q̈[k−1], the midpoint's q̈_m and q̈[k], so
// Simpson's rule is exact: q̇[k] = q̇[k−1] + dt/6 (q̈[k−1] + 4 q̈_m + q̈[k]) and
// q[k] = q[k−1] + dt q̇[k−1] + dt²/6 (q̈[k−1] + 2 q̈_m). The first defines q̈_m (MidpointWeights);
// with it the second reads q[k] = q[k−1] + dt/2 (q̇[k−1] + q̇[k]) + dt²/12 (q̈[k−1] − q̈[k]).
void addSimpsonSteps(const VariableLayout& layout, ConstraintTerms& terms) {
  const int nq = layout.nq();
  terms.push_back(
      std::make_unique<IntegrationStepConstraint>("joint_position_step", layout, layout.q(0), nq,
                                                  std::vector<StepPart>{{layout.qd(0), true, 0.5, 1},
                                                                        {layout.qd(0), false, 0.5, 1},
                                                                        {layout.qdd(0), true, 1.0 / 12.0, 2},
                                                                        {layout.qdd(0), false, -1.0 / 12.0, 2}}));
}

}  // namespace

ConstraintTerms makeConstraintTerms(const Model& model, const VariableLayout& layout, const Formulation& formulation) {
  const bool cubic = fullModelMomentumAtKnots(formulation.discretization);
  ConstraintTerms terms;
  terms.push_back(std::make_unique<ComDynamicsConstraint>(model));         // (9)
  terms.push_back(std::make_unique<CentroidalDynamicsConstraint>(model));  // (10)
  terms.push_back(std::make_unique<LinearMomentumConstraint>(model));      // (11) linear: h = m ṙ
  terms.push_back(std::make_unique<MomentumConstraint>(cubic ? 0 : 3));    // (11): h = A(q) q̇
  if (cubic) terms.push_back(std::make_unique<MomentumRateConstraint>());
  terms.push_back(std::make_unique<ComPositionConstraint>());  // (17)
  terms.push_back(std::make_unique<FrictionConeConstraint>());
  if (formulation.actuator_limits) terms.push_back(std::make_unique<ActuatorLimitConstraint>(model));
  if (formulation.self_collision && !model.collision_pairs.empty()) {
    terms.push_back(std::make_unique<SelfCollisionConstraint>(model));
  }
  if (formulation.discretization == Discretization::kHermiteSimpson) {
    terms.push_back(std::make_unique<MidpointBalanceConstraint>(model));
    addSimpsonSteps(layout, terms);
  } else if (cubic) {
    addCubicSteps(layout, terms);
  } else {
    addBackwardEulerSteps(layout, terms);
  }
  return terms;
}

ConstraintSet::ConstraintSet(const Model& model, const VariableLayout& layout, const Formulation& formulation,
                             const KnotEvaluator& structure_eval)
    : formulation_(formulation), terms_(makeConstraintTerms(model, layout, formulation)), rows_(layout.knots()) {
  through_acceleration_ =
      std::any_of(terms_.begin(), terms_.end(), [](const auto& term) { return term->throughAcceleration(); });
  through_inverse_dynamics_ =
      std::any_of(terms_.begin(), terms_.end(), [](const auto& term) { return term->throughInverseDynamics(); });
  for (auto& term : terms_) {
    term->setBlock(term->perInterval() ? rows_.addIntervalBlock(term->rows()) : rows_.addKnotBlock(term->rows()));
  }
  const std::vector<double> zero(static_cast<size_t>(layout.size()), 0.0);
  const TermContext c{model, layout, zero.data(), structure_eval};
  forEachBlock(
      [&](const ConstraintTerm& term, int k, int) { term.calcDiff(c, k, [&](int, int, double) { ++non_zeros_; }); });
}

void ConstraintSet::setProblem(const PlanningProblem& problem) {
  for (auto& term : terms_) term->setProblem(problem);
}

void ConstraintSet::bounds(double* lower, double* upper) const {
  forEachBlock([&](const ConstraintTerm& term, int k, int row) {
    term.bounds(lower + row, upper + row);
    if (k == 0 && !term.perInterval() && term.waivedAtStart()) {
      std::fill_n(lower + row, term.rows(), -kIpoptInfinity);
      std::fill_n(upper + row, term.rows(), kIpoptInfinity);
    }
  });
}

void ConstraintSet::rowScaling(const TypicalMagnitudes& typical, double* scaling) const {
  // Each term's scaling is the same at every knot: computed once, copied to each block.
  std::vector<std::vector<double>> per_term;
  for (const auto& term : terms_) {
    per_term.emplace_back(static_cast<size_t>(term->rows()));
    term->rowScaling(typical, per_term.back().data());
  }
  forEachBlock([&](const ConstraintTerm& term, int, int row) {
    for (size_t t = 0; t < terms_.size(); ++t) {
      if (terms_[t].get() == &term) std::copy(per_term[t].begin(), per_term[t].end(), scaling + row);
    }
  });
}

void ConstraintSet::values(const TermContext& c, double* g) const {
  forEachBlock([&](const ConstraintTerm& term, int k, int row) { term.calc(c, k, g + row); });
}

void ConstraintSet::jacobianStructure(const TermContext& c, int* rows, int* cols) const {
  int n = 0;
  forEachBlock([&](const ConstraintTerm& term, int k, int row) {
    term.calcDiff(c, k, [&](int i, int j, double) {
      rows[n] = row + i;
      cols[n] = j;
      ++n;
    });
  });
}

void ConstraintSet::jacobianValues(const TermContext& c, double* values) const {
  int n = 0;
  forEachBlock([&](const ConstraintTerm& term, int k, int) {
    term.calcDiff(c, k, [&](int, int, double v) { values[n++] = v; });
  });
}

}  // namespace momentum
