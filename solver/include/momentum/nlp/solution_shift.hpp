#pragma once
// A solution advanced along time by s knots (s need not be whole): the start of a re-plan that
// begins later on the same motion (the shifted warm start of MPC). Knot k takes the variables and
// bound multipliers of knot k + s, interval k the row multipliers of interval k + s, linear between
// the two around a fractional s; past the end they repeat the last ones (a plan ends at rest, so its
// last knot is a steady state). Linear in q is not the plan's spline: a start, not a solution.
#include "momentum/nlp/ipopt_adapter.hpp"
#include "momentum/nlp/row_layout.hpp"
#include "momentum/nlp/variable_layout.hpp"

namespace momentum {

// knots >= 0; a shift beyond the horizon leaves every knot at the last one.
void shiftSolution(const VariableLayout& variables, const RowLayout& rows, double knots, NlpSolution& solution);

// The general form, for a grid of another step as well (a shrinking horizon, the same knots over a
// shorter time): knot k takes knot `offset + scale k` of the solution (offset >= 0, scale > 0;
// scale = new dt / old dt), interval k likewise, clamped to the last.
void resampleSolution(const VariableLayout& variables, const RowLayout& rows, double offset, double scale,
                      NlpSolution& solution);

}  // namespace momentum
