#pragma once
// The checks ros2_control's joint_trajectory_controller applies to a trajectory before it takes it
// (JointTrajectoryController::validate_trajectory_msg, ros2_controllers' humble and jazzy branches,
// read there and restated here), so that a test of ours refuses what those controllers refuse. Only
// the parameter defaults differ between the two: Humble allows a last point that still moves and
// refuses every effort field; Jazzy refuses a moving last point and takes effort only from a
// controller that commands effort.
#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "trajectory_msgs.h"

namespace momentum::test {

struct JointTrajectoryControllerRules {
  std::string release;              // "humble" or "jazzy", for messages
  std::vector<std::string> joints;  // the controller's `joints` parameter
  bool allow_partial_joints_goal = false;
  bool allow_nonzero_velocity_at_trajectory_end = false;
  bool allow_integration_in_goal_trajectories = false;
  bool effort_command_interface = false;
  bool effort_refused_always = false;  // Humble: "not supported" whatever the interfaces
  double now = 0.0;                    // the controller's clock, s

  static JointTrajectoryControllerRules humble(std::vector<std::string> joints) {
    JointTrajectoryControllerRules r;
    r.release = "humble";
    r.joints = std::move(joints);
    r.allow_nonzero_velocity_at_trajectory_end = true;
    r.effort_refused_always = true;
    return r;
  }
  static JointTrajectoryControllerRules jazzy(std::vector<std::string> joints, bool effort_interface = false) {
    JointTrajectoryControllerRules r;
    r.release = "jazzy";
    r.joints = std::move(joints);
    r.effort_command_interface = effort_interface;
    return r;
  }
};

// nullopt when the controller takes the trajectory, else why it refuses it.
inline std::optional<std::string> refusal(const JointTrajectoryControllerRules& rules,
                                          const trajectory_msgs::msg::dds_::JointTrajectory_& t) {
  const auto seconds = [](const builtin_interfaces::msg::dds_::Duration_& d) { return d.sec() + 1e-9 * d.nanosec(); };
  const size_t n = t.joint_names().size();
  if (!rules.allow_partial_joints_goal && n != rules.joints.size()) {
    return "joints on the trajectory (" + std::to_string(n) + ") do not match the controller's (" +
           std::to_string(rules.joints.size()) + ")";
  }
  if (n == 0) return std::string("no joint names");
  if (t.points().empty()) return std::string("no points");
  for (const auto& name : t.joint_names()) {
    if (std::find(rules.joints.begin(), rules.joints.end(), name) == rules.joints.end()) {
      return "joint '" + name + "' is not one of the controller's";
    }
  }
  if (!rules.allow_nonzero_velocity_at_trajectory_end) {
    const auto& v = t.points().back().velocities();
    for (size_t i = 0; i < v.size(); ++i) {
      if (std::fabs(v[i]) > std::numeric_limits<float>::epsilon()) {
        return "the last point's velocity of " + t.joint_names()[std::min(i, n - 1)] +
               " is not zero: " + std::to_string(v[i]);
      }
    }
  }
  const double start = t.header().stamp().sec() + 1e-9 * t.header().stamp().nanosec();
  if (start != 0.0 && start + seconds(t.points().back().time_from_start()) < rules.now) {
    return std::string("a non-zero start time and it ends in the past");
  }
  const auto field = [&](const std::vector<double>& f, const char* what, size_t i,
                         bool empty_ok) -> std::optional<std::string> {
    if ((empty_ok && f.empty()) || f.size() == n) return std::nullopt;
    return std::string(what) + " of point " + std::to_string(i) + " has " + std::to_string(f.size()) + " entries for " +
           std::to_string(n) + " joints";
  };
  for (size_t i = 0; i < t.points().size(); ++i) {
    const auto& p = t.points()[i];
    if (i > 0 && seconds(p.time_from_start()) <= seconds(t.points()[i - 1].time_from_start())) {
      return "time_from_start of points " + std::to_string(i - 1) + " and " + std::to_string(i) +
             " is not strictly increasing";
    }
    if (rules.allow_integration_in_goal_trajectories) {
      if (p.positions().empty() && p.velocities().empty() && p.accelerations().empty()) {
        return "point " + std::to_string(i) + " has no position, velocity or acceleration";
      }
      for (const auto& [f, what] : {std::pair{&p.positions(), "positions"}, std::pair{&p.velocities(), "velocities"},
                                    std::pair{&p.accelerations(), "accelerations"}}) {
        if (auto why = field(*f, what, i, true)) return why;
      }
    } else {
      if (auto why = field(p.positions(), "positions", i, false)) return why;
      if (auto why = field(p.velocities(), "velocities", i, true)) return why;
      if (auto why = field(p.accelerations(), "accelerations", i, true)) return why;
    }
    if (!p.effort().empty() && (rules.effort_refused_always || !rules.effort_command_interface)) {
      return rules.effort_refused_always ? std::string("effort fields are not supported")
                                         : std::string("effort fields without the effort command interface");
    }
  }
  return std::nullopt;
}

}  // namespace momentum::test
