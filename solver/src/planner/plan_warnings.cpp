#include "momentum/planner/plan_warnings.hpp"

#include <cmath>
#include <sstream>

namespace momentum {

std::vector<std::string> planWarnings(const PlanningProblem& problem, const plan::Plan& plan) {
  using B = PlanWarningBounds;
  std::vector<std::string> out = problem.warnings;
  std::ostringstream w;
  w.precision(3);
  auto add = [&] {
    out.push_back(w.str());
    w.str("");
  };
  if (problem.dt < B::min_dt) {
    w << "dt " << problem.dt << " s is below the controller's 2 ms tick: the plan cannot be executed as planned";
    add();
  }
  if (plan.knots_size() == 0) return out;
  const double horizon = problem.dt * problem.intervals;
  for (const auto& e : plan.goal_errors().end_effectors()) {
    if (e.position_error() > B::goal_position) {
      w << "the " << e.name() << " end effector ends " << 100.0 * e.position_error() << " cm from its goal (over "
        << 100.0 * B::goal_position << " cm): out of reach within the task's limits and its " << horizon
        << " s horizon";
      add();
    }
    if (e.orientation_error() > B::goal_orientation) {
      w << "the " << e.name() << " end effector ends " << e.orientation_error() * 180.0 / M_PI
        << " deg from its goal orientation (over " << B::goal_orientation * 180.0 / M_PI << " deg)";
      add();
    }
  }
  if (plan.goal_errors().base_position_error() > B::goal_position) {
    w << "the base ends " << 100.0 * plan.goal_errors().base_position_error() << " cm from its goal (over "
      << 100.0 * B::goal_position << " cm) in the " << horizon << " s horizon";
    add();
  }
  return out;
}

}  // namespace momentum
