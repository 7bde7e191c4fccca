#pragma once
// An in-process solve with a progress line: while the planner works on a thread of its own, one
// line on stderr is redrawn with the iteration, objective, infeasibility and time, when stderr is a
// terminal (nothing otherwise: logs and pipes get the summary alone). The line is cleared at the end.
#include "momentum/planner/planner.hpp"

namespace momentum::cli {

plan::Plan solveWithProgressLine(Planner& planner, const task::Task& task);

}  // namespace momentum::cli
