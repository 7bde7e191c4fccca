#include "momentum/nlp/solution_shift.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace momentum {
namespace {

// `count` blocks of `size` values from v[begin], each taking the values `shift` blocks later
// (linear between the two blocks around it); those past the last block take the last.
void shiftBlocks(std::vector<double>& v, int begin, int count, int size, double shift) {
  if (count <= 0 || size <= 0 || !(shift > 0.0)) return;
  const auto at = [&](int b, int i) -> double& { return v[static_cast<size_t>(begin + b * size + i)]; };
  const int whole = static_cast<int>(std::floor(shift));
  const double part = shift - whole;
  // In order: block b reads blocks b + whole and b + whole + 1, both at or after b, not yet written.
  for (int b = 0; b < count; ++b) {
    const int from = std::min(b + whole, count - 1), next = std::min(b + whole + 1, count - 1);
    for (int i = 0; i < size; ++i) at(b, i) = (1.0 - part) * at(from, i) + part * at(next, i);
  }
}

}  // namespace

void shiftSolution(const VariableLayout& variables, const RowLayout& rows, double knots, NlpSolution& solution) {
  if (!(knots >= 0.0) || !std::isfinite(knots))
    throw std::invalid_argument("shiftSolution: the shift must be finite and >= 0");
  const auto n = static_cast<size_t>(variables.size());
  if (solution.x.size() != n || solution.z_lower.size() != n || solution.z_upper.size() != n ||
      solution.lambda.size() != static_cast<size_t>(rows.size())) {
    throw std::invalid_argument("shiftSolution: the solution's sizes do not match the layouts");
  }
  const int per_knot = variables.perKnot();
  for (auto* v : {&solution.x, &solution.z_lower, &solution.z_upper}) {
    shiftBlocks(*v, 0, variables.knots(), per_knot, knots);
  }
  shiftBlocks(solution.lambda, 0, rows.knots(), rows.knotRows(), knots);
  shiftBlocks(solution.lambda, rows.knots() * rows.knotRows(), rows.knots() - 1, rows.intervalRows(), knots);
}

}  // namespace momentum
