#pragma once
// One term of the cost (paper eq. 8): a residual r of a few variables of one knot with a quadratic
// activation, Σ_i w_i r_i² (Crocoddyl's residual + activation). The term is the model, shared
// read-only by every thread; CostData is its data twin, one per thread (createData()).
#include <memory>
#include <vector>

#include "momentum/nlp/problem.hpp"
#include "momentum/nlp/term_context.hpp"

namespace momentum {

struct CostData {
  VectorX residual;
  MatrixX jacobian;  // ∂r / ∂(the term's variables): residual × variables()
};

class CostTerm {
 public:
  CostTerm(std::vector<int> variables, VectorX weight) : variables_(std::move(variables)), weight_(std::move(weight)) {}
  virtual ~CostTerm() = default;
  CostTerm(const CostTerm&) = delete;
  CostTerm& operator=(const CostTerm&) = delete;

  virtual const char* name() const = 0;
  // Goal terms also make the terminal cost: PlanningProblem::terminal_weight times at the last knot.
  virtual bool goal() const { return false; }
  // The residual goes through the kinematic model (nonlinear in q): the exact Hessian differences
  // its gradient, Gauss-Newton leaves its curvature out. Otherwise it is linear in the variables
  // and its Gauss-Newton Hessian 2 Jᵀ W J is exact.
  virtual bool kinematic() const { return false; }
  // The Jacobian selects variables (an identity): the Gauss-Newton Hessian is diagonal.
  virtual bool diagonal() const { return false; }

  // Sized for this term; holds the constant Jacobian of a linear term (the identity of a diagonal one).
  virtual CostData createData() const;
  // The residual at one knot.
  virtual void calc(CostData& data, const KnotPoint& point) const = 0;
  // Its Jacobian (after calc at the same point); nothing to do for a constant one.
  virtual void calcDiff(CostData&, const KnotPoint&) const {}

  // Offsets within a knot (from VariableLayout::knot(k)) of the variables r depends on.
  const std::vector<int>& variables() const { return variables_; }
  const VectorX& weight() const { return weight_; }

 protected:
  std::vector<int> variables_;
  VectorX weight_;
};

using CostTerms = std::vector<std::unique_ptr<CostTerm>>;

// Offsets [begin, begin + count) as a variable list.
std::vector<int> variableRange(int begin, int count);

}  // namespace momentum
