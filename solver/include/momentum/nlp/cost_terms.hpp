#pragma once
// The registry of cost terms: which terms a planning problem has, in a fixed order. Adding a term
// is one file in costs/ and one line in cost_terms.cpp.
#include "momentum/nlp/cost_term.hpp"

namespace momentum {

// The terms of `problem` (terms whose weights are all zero are left out).
CostTerms makeCostTerms(const Model& model, const VariableLayout& layout, const PlanningProblem& problem);

// Every term any problem on `model` can have, with unit weights: the Hessian's sparsity is built
// from these, so that it is the same for every task solved on one horizon.
CostTerms makeEveryCostTerm(const Model& model, const VariableLayout& layout);

}  // namespace momentum
