#pragma once
// What about a plan deserves a look although the solver says OK: a goal it does not reach, a time
// step finer than the controller can execute, a deprecated task field. They travel in the plan
// (Plan.warnings, PlanResult.warnings on the wire) and every summary prints them.
#include <string>
#include <vector>

#include "momentum/nlp/problem.hpp"
#include "momentum/plan.pb.h"

namespace momentum {

struct PlanWarningBounds {
  // Goal errors at the last knot beyond which the goal counts as not reached (the README's
  // tracking acceptance is 2 cm).
  static constexpr double goal_position = 0.02;       // m, end effectors and base
  static constexpr double goal_orientation = 0.0873;  // rad (5°)
  // The controller runs at 500 Hz: knots closer than its 2 ms tick are never executed as planned.
  static constexpr double min_dt = 0.002;  // s
};

// The warnings of `plan` (filled from `problem`), in a fixed order: the problem's own (deprecated
// fields), the time step, then each goal not reached.
std::vector<std::string> planWarnings(const PlanningProblem& problem, const plan::Plan& plan);

}  // namespace momentum
