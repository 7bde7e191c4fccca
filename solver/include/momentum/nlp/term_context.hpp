#pragma once
// What every cost and constraint term reads at one iterate: the variables, where they live, and the
// knots' kinematics computed once for that iterate (knot_evaluator.hpp).
#include "momentum/model/model.hpp"
#include "momentum/nlp/knot_evaluator.hpp"
#include "momentum/nlp/variable_layout.hpp"

namespace momentum {

struct TermContext {
  const Model& model;
  const VariableLayout& layout;
  const double* x;
  const KnotEvaluator& eval;
};

// One knot of the iterate: its variables (x at VariableLayout::knot(k)) and its kinematics.
struct KnotPoint {
  const double* x;
  const KnotKinematics& kinematics;
  int k;
};

}  // namespace momentum
