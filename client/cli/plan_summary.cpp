#include "plan_summary.hpp"

#include <cmath>
#include <sstream>

#include "momentum/common/text_proto.hpp"

namespace momentum::cli {

std::string planSummary(const plan::Plan& plan) {
  const auto& s = plan.statistics();
  std::ostringstream out;
  out.setf(std::ios::fixed);
  out.precision(3);
  out << plan.task_name() << ": " << plan::Status_Name(s.status());
  // No trajectory (refused, busy, handed back, timed out before a solve): the reason is all there is.
  auto warnings = [&] {
    for (const auto& w : plan.warnings()) out << "; warning: " << w;
    return out.str();
  };
  if (s.status() == plan::INVALID_REQUEST || plan.knots_size() == 0) {
    out << " (" << s.message() << ")";
    return warnings();
  }
  out << " (" << s.ipopt_status() << "), " << s.iterations() << " iterations, " << s.wall_time() * 1e3 << " ms";
  if (s.warm_started()) out << " warm";
  for (const auto& e : plan.goal_errors().end_effectors()) {
    out << ", " << e.name() << " error " << e.position_error() * 100 << " cm";
    if (e.orientation_error() > 0) out << " / " << e.orientation_error() * 180 / M_PI << " deg";
  }
  const auto& g = plan.goal_errors();
  if (g.base_position_error() > 0) out << ", base error " << g.base_position_error() * 100 << " cm";
  out << ", ball travel " << g.ball_travel() << " m";
  out.precision(2);
  out << std::scientific << ", violation " << s.constraint_violation() << ", |h_N| " << g.final_momentum_norm()
      << ", consistency " << s.dynamic_consistency() << " N m (" << s.reference_dynamic_consistency()
      << " on the tracked reference), final max |qd| " << g.final_max_velocity() << ", max |u|/limit "
      << plan.actuator_check().max_ratio() << ", min self-collision distance "
      << 100.0 * plan.collision_check().min_distance() << " cm (" << plan.collision_check().closest_pair() << ")";
  return warnings();
}

std::string planSummaryJson(const plan::Plan& plan) {
  plan::Plan summary = plan;
  summary.clear_knots();
  summary.clear_task();
  summary.clear_joint_names();
  return toJson(summary, {.one_line = true, .with_defaults = true});
}

}  // namespace momentum::cli
