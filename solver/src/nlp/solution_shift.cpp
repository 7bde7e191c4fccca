#include "momentum/nlp/solution_shift.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace momentum {
namespace {

// `count` blocks of `size` values from v[begin], block b taking the values at fractional block
// offset + scale b of the original (linear between the two blocks around it; past the last block,
// the last). From a copy: with scale < 1 a block reads blocks before it.
void resampleBlocks(std::vector<double>& v, int begin, int count, int size, double offset, double scale) {
  if (count <= 0 || size <= 0 || (offset == 0.0 && scale == 1.0)) return;
  const std::vector<double> original(v.begin() + begin, v.begin() + begin + count * size);
  const auto from = [&](int b, int i) { return original[static_cast<size_t>(b * size + i)]; };
  for (int b = 0; b < count; ++b) {
    const double at = std::min(offset + scale * b, static_cast<double>(count - 1));
    const int whole = static_cast<int>(std::floor(at));
    const double part = at - whole;
    const int next = std::min(whole + 1, count - 1);
    for (int i = 0; i < size; ++i) {
      v[static_cast<size_t>(begin + b * size + i)] = (1.0 - part) * from(whole, i) + part * from(next, i);
    }
  }
}

}  // namespace

void shiftSolution(const VariableLayout& variables, const RowLayout& rows, double knots, NlpSolution& solution) {
  resampleSolution(variables, rows, knots, 1.0, solution);
}

void resampleSolution(const VariableLayout& variables, const RowLayout& rows, double offset, double scale,
                      NlpSolution& solution) {
  if (!(offset >= 0.0) || !std::isfinite(offset))
    throw std::invalid_argument("shiftSolution: the shift must be finite and >= 0");
  if (!(scale > 0.0) || !std::isfinite(scale))
    throw std::invalid_argument("resampleSolution: the scale must be finite and > 0");
  const auto n = static_cast<size_t>(variables.size());
  if (solution.x.size() != n || solution.z_lower.size() != n || solution.z_upper.size() != n ||
      solution.lambda.size() != static_cast<size_t>(rows.size())) {
    throw std::invalid_argument("shiftSolution: the solution's sizes do not match the layouts");
  }
  const int per_knot = variables.perKnot();
  for (auto* v : {&solution.x, &solution.z_lower, &solution.z_upper}) {
    resampleBlocks(*v, 0, variables.knots(), per_knot, offset, scale);
  }
  resampleBlocks(solution.lambda, 0, rows.knots(), rows.knotRows(), offset, scale);
  resampleBlocks(solution.lambda, rows.knots() * rows.knotRows(), rows.knots() - 1, rows.intervalRows(), offset, scale);
}
}  // namespace momentum
