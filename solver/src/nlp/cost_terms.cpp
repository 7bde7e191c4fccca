#include "momentum/nlp/cost_terms.hpp"

#include "momentum/nlp/costs/base_position.hpp"
#include "momentum/nlp/costs/com_over_contact.hpp"
#include "momentum/nlp/costs/end_effector_orientation.hpp"
#include "momentum/nlp/costs/end_effector_position.hpp"
#include "momentum/nlp/costs/joint_acceleration.hpp"
#include "momentum/nlp/costs/momentum_rate.hpp"

namespace momentum {
namespace {

using EndEffectorTermFactory = std::unique_ptr<CostTerm> (*)(const Model&, const VariableLayout&,
                                                             const PlanningProblem&, int objective);
using TermFactory = std::unique_ptr<CostTerm> (*)(const Model&, const VariableLayout&, const PlanningProblem&);

// The registry: terms of each end-effector objective, then the terms of the whole problem.
constexpr EndEffectorTermFactory kEndEffectorTerms[] = {
    &EndEffectorPositionCost::make,
    &EndEffectorOrientationCost::make,
};
constexpr TermFactory kProblemTerms[] = {
    &BasePositionCost::make,
    &MomentumRateCost::make,
    &ComOverContactCost::make,
    &JointAccelerationCost::make,
};

}  // namespace

CostTerms makeCostTerms(const Model& model, const VariableLayout& layout, const PlanningProblem& problem) {
  CostTerms terms;
  for (size_t i = 0; i < problem.end_effectors.size(); ++i) {
    for (const auto make : kEndEffectorTerms) {
      if (auto term = make(model, layout, problem, static_cast<int>(i))) terms.push_back(std::move(term));
    }
  }
  for (const auto make : kProblemTerms) {
    if (auto term = make(model, layout, problem)) terms.push_back(std::move(term));
  }
  return terms;
}

CostTerms makeEveryCostTerm(const Model& model, const VariableLayout& layout) {
  PlanningProblem every;
  for (size_t e = 0; e < model.end_effectors.size(); ++e) {
    EndEffectorObjective o;
    o.end_effector = static_cast<int>(e);
    o.position_weight.setOnes();
    o.orientation = Eigen::Quaterniond::Identity();
    o.orientation_weight.setOnes();
    every.end_effectors.push_back(o);
  }
  every.base_weight.setOnes();
  every.momentum_rate_weight.setOnes();
  every.com_weight = 1.0;
  every.joint_acceleration_weight = VectorX::Ones(model.nq());
  return makeCostTerms(model, layout, every);
}

}  // namespace momentum
