#pragma once
// The registry of cost terms: which terms a planning problem has, in a fixed order. Adding a term
// is its class in costs/ (header and source, with make() and enable()) and one line in
// cost_terms.cpp; nlp_terms_test then checks it against finite differences by name.
#include "momentum/nlp/cost_term.hpp"

namespace momentum {

// The terms of `problem` (terms whose weights are all zero are left out).
CostTerms makeCostTerms(const Model& model, const VariableLayout& layout, const PlanningProblem& problem);

// A problem with every registered term turned on (unit weights, an objective per end effector):
// the Hessian's sparsity is built from its terms, so that it is the same for every task solved on
// one horizon, and nlp_terms_test checks each of them.
PlanningProblem everyCostTermProblem(const Model& model);
CostTerms makeEveryCostTerm(const Model& model, const VariableLayout& layout);

}  // namespace momentum
