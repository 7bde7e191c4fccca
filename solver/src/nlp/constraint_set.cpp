#include "momentum/nlp/constraint_set.hpp"

#include <algorithm>

#include "momentum/nlp/constraints/angular_momentum.hpp"
#include "momentum/nlp/constraints/backward_euler.hpp"
#include "momentum/nlp/constraints/centroidal_dynamics.hpp"
#include "momentum/nlp/constraints/com_dynamics.hpp"
#include "momentum/nlp/constraints/com_position.hpp"
#include "momentum/nlp/constraints/com_trapezoid.hpp"
#include "momentum/nlp/constraints/friction_cone.hpp"
#include "momentum/nlp/constraints/linear_momentum.hpp"

namespace momentum {

// (11) ties the linear momentum to the COM velocity ṙ, so (16) ṙ[k] − ṙ[k−1] = r̈[k] dt follows
// from (9), (10), (11) and (14); stating it again would make the constraint Jacobian rank-deficient.
ConstraintTerms makeConstraintTerms(const Model& model, const VariableLayout& layout) {
  const int nq = layout.nq();
  ConstraintTerms terms;
  terms.push_back(std::make_unique<ComDynamicsConstraint>(model));         // (9)
  terms.push_back(std::make_unique<CentroidalDynamicsConstraint>(model));  // (10)
  terms.push_back(std::make_unique<LinearMomentumConstraint>(model));      // (11) linear
  terms.push_back(std::make_unique<AngularMomentumConstraint>());          // (11) angular
  terms.push_back(std::make_unique<ComPositionConstraint>());              // (17)
  terms.push_back(std::make_unique<FrictionConeConstraint>());
  terms.push_back(
      std::make_unique<BackwardEulerConstraint>("joint_position_step", layout, layout.q(0), layout.qd(0), nq));  // (12)
  terms.push_back(std::make_unique<BackwardEulerConstraint>("joint_velocity_step", layout, layout.qd(0), layout.qdd(0),
                                                            nq));  // (13)
  terms.push_back(std::make_unique<BackwardEulerConstraint>("momentum_step", layout, layout.momentum(0),
                                                            layout.momentumRate(0), 6));  // (14)
  terms.push_back(std::make_unique<ComTrapezoidConstraint>());                            // (15)
  return terms;
}

ConstraintSet::ConstraintSet(const Model& model, const VariableLayout& layout, const KnotEvaluator& structure_eval)
    : terms_(makeConstraintTerms(model, layout)), rows_(layout.knots()) {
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
  forEachBlock([&](const ConstraintTerm& term, int, int row) { term.bounds(lower + row, upper + row); });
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
