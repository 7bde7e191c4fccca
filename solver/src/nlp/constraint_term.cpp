#include "momentum/nlp/constraint_term.hpp"

#include <algorithm>

namespace momentum {

void ConstraintTerm::bounds(double* lower, double* upper) const {
  std::fill(lower, lower + rows(), 0.0);
  std::fill(upper, upper + rows(), 0.0);
}

void ConstraintTerm::rowScaling(const TypicalMagnitudes&, double* scaling) const {
  std::fill(scaling, scaling + rows(), 1.0);
}

}  // namespace momentum
