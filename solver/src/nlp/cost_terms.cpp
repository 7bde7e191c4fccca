#include "momentum/nlp/cost_terms.hpp"

#include "momentum/nlp/costs/base_position.hpp"
#include "momentum/nlp/costs/com_over_contact.hpp"
#include "momentum/nlp/costs/end_effector_orientation.hpp"
#include "momentum/nlp/costs/end_effector_position.hpp"
#include "momentum/nlp/costs/joint_acceleration.hpp"
#include "momentum/nlp/costs/momentum_rate.hpp"

namespace momentum {
namespace {

// A term of each end-effector objective, or of the whole problem: how to make it from a problem
// (nullptr when its weights are zero), and how to turn it on in a problem.
struct EndEffectorTermEntry {
  std::unique_ptr<CostTerm> (*make)(const Model&, const VariableLayout&, const PlanningProblem&, int objective);
  void (*enable)(const Model&, PlanningProblem&, int objective);
};
struct ProblemTermEntry {
  std::unique_ptr<CostTerm> (*make)(const Model&, const VariableLayout&, const PlanningProblem&);
  void (*enable)(const Model&, PlanningProblem&);
};

// The registry, one line a term: terms of each end-effector objective, then of the whole problem.
constexpr EndEffectorTermEntry kEndEffectorTerms[] = {
    {&EndEffectorPositionCost::make, &EndEffectorPositionCost::enable},
    {&EndEffectorOrientationCost::make, &EndEffectorOrientationCost::enable},
};
constexpr ProblemTermEntry kProblemTerms[] = {
    {&BasePositionCost::make, &BasePositionCost::enable},
    {&MomentumRateCost::make, &MomentumRateCost::enable},
    {&ComOverContactCost::make, &ComOverContactCost::enable},
    {&JointAccelerationCost::make, &JointAccelerationCost::enable},
};

}  // namespace

CostTerms makeCostTerms(const Model& model, const VariableLayout& layout, const PlanningProblem& problem) {
  CostTerms terms;
  for (size_t i = 0; i < problem.end_effectors.size(); ++i) {
    for (const auto& entry : kEndEffectorTerms) {
      if (auto term = entry.make(model, layout, problem, static_cast<int>(i))) terms.push_back(std::move(term));
    }
  }
  for (const auto& entry : kProblemTerms) {
    if (auto term = entry.make(model, layout, problem)) terms.push_back(std::move(term));
  }
  return terms;
}

PlanningProblem everyCostTermProblem(const Model& model) {
  PlanningProblem every;
  for (size_t e = 0; e < model.end_effectors.size(); ++e) {
    // Made in place: copying an objective whose orientation is empty trips GCC's
    // -Wmaybe-uninitialized on Eigen's storage at -O2 (the sanitizer build).
    every.end_effectors.emplace_back().end_effector = static_cast<int>(e);
    for (const auto& entry : kEndEffectorTerms) entry.enable(model, every, static_cast<int>(e));
  }
  for (const auto& entry : kProblemTerms) entry.enable(model, every);
  return every;
}

CostTerms makeEveryCostTerm(const Model& model, const VariableLayout& layout) {
  return makeCostTerms(model, layout, everyCostTermProblem(model));
}

}  // namespace momentum
