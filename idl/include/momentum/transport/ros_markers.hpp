#pragma once
// A plan as RViz and Foxglove draw it: visualization_msgs/MarkerArray on rt/momentum/plan_markers,
// frame "world", stamped with the plan's start. One array replaces the last (its first marker
// deletes every marker of the namespace), so a viewer shows the newest plan only:
//   id 1..E   LINE_STRIP, each end effector's path through the knots (end_effector_names order)
//   id 20     LINE_STRIP, the ball's centre
//   id 21     LINE_STRIP, the centre of mass
//   id 30..   SPHERE, each end-effector goal of the task, and the base goal if it has one (a
//             weight), at the ball's height
#include "momentum/model/model.hpp"
#include "momentum/plan.pb.h"
#include "visualization_msgs.h"

namespace momentum::transport {

inline constexpr const char* kPlanMarkerNamespace = "momentum/plan";

// Throws std::invalid_argument when the plan is not of this model.
visualization_msgs::msg::dds_::MarkerArray_ toPlanMarkers(const plan::Plan& plan, const Model& model);

}  // namespace momentum::transport
