#pragma once
// All constraint terms of the trajectory optimization with their rows (row_layout.hpp): the rows'
// values, bounds, scaling and Jacobian as Ipopt's vectors and triplets. The Jacobian's structure
// is walked from the terms themselves, so it cannot disagree with their values.
#include <memory>
#include <vector>

#include "momentum/nlp/constraint_term.hpp"

namespace momentum {

using ConstraintTerms = std::vector<std::unique_ptr<ConstraintTerm>>;

// The registry: every constraint of the formulation, in row order. Adding a constraint is one file
// in constraints/ and one line in constraint_set.cpp.
ConstraintTerms makeConstraintTerms(const Model& model, const VariableLayout& layout, const Formulation& formulation);

class ConstraintSet {
 public:
  ConstraintSet(const Model& model, const VariableLayout& layout, const Formulation& formulation,
                const KnotEvaluator& structure_eval);

  const RowLayout& rows() const { return rows_; }
  int size() const { return rows_.size(); }
  int nonZeros() const { return non_zeros_; }
  const ConstraintTerms& terms() const { return terms_; }
  const Formulation& formulation() const { return formulation_; }
  Discretization discretization() const { return formulation_.discretization; }
  // Some term's rows go through the momentum rate (ConstraintTerm::throughAcceleration).
  bool throughAcceleration() const { return through_acceleration_; }
  // Some term's rows go through the inverse dynamics (ConstraintTerm::throughInverseDynamics).
  bool throughInverseDynamics() const { return through_inverse_dynamics_; }
  void setProblem(const PlanningProblem& problem);

  void bounds(double* lower, double* upper) const;
  void rowScaling(const TypicalMagnitudes& typical, double* scaling) const;
  void values(const TermContext& c, double* g) const;
  void jacobianStructure(const TermContext& c, int* rows, int* cols) const;
  void jacobianValues(const TermContext& c, double* values) const;

  // Each term's block at knot (or interval) k: f(term, k, first row).
  template <class F>
  void forEachBlock(F&& f) const {
    for (int k = 0; k < rows_.knots(); ++k) {
      for (const auto& term : terms_) {
        if (!term->perInterval()) f(*term, k, rows_.row(term->block(), k));
      }
    }
    for (int k = 1; k < rows_.knots(); ++k) {
      for (const auto& term : terms_) {
        if (term->perInterval()) f(*term, k, rows_.row(term->block(), k));
      }
    }
  }

 private:
  Formulation formulation_;
  ConstraintTerms terms_;
  RowLayout rows_;
  int non_zeros_ = 0;
  // Read per knot by the Hessian: computed once.
  bool through_acceleration_ = false;
  bool through_inverse_dynamics_ = false;
};

}  // namespace momentum
