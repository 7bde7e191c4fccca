#pragma once
// What the ROS 2 messages made from a plan share (ros_trajectories.cpp, ros_markers.cpp): the check
// that the plan is of the model, and ROS's Time and Duration.
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

#include "builtin_interfaces.h"
#include "momentum/model/model.hpp"
#include "momentum/plan.pb.h"

namespace momentum::transport {

// Throws std::invalid_argument when the plan's coordinates are not the model's.
inline void requireModelsPlan(const plan::Plan& p, const Model& model) {
  const auto names = model.jointNames();
  if (p.joint_names_size() != model.nq()) {
    throw std::invalid_argument("the plan has " + std::to_string(p.joint_names_size()) + " coordinates, the model " +
                                std::to_string(model.nq()));
  }
  for (int i = 0; i < model.nq(); ++i) {
    if (p.joint_names(i) != names[static_cast<size_t>(i)]) {
      throw std::invalid_argument("the plan's coordinate " + std::to_string(i) + " is '" + p.joint_names(i) +
                                  "', the model's '" + names[static_cast<size_t>(i)] + "'");
    }
  }
  for (const auto& k : p.knots()) {
    if (k.q_size() != model.nq() || k.qd_size() != model.nq() || k.qdd_size() != model.nq()) {
      throw std::invalid_argument("a knot of the plan does not have " + std::to_string(model.nq()) +
                                  " positions, velocities and accelerations");
    }
  }
}

// Whole seconds and nanoseconds, as ROS's Time and Duration carry them. Apart, not as nanoseconds in
// one double: since the epoch a double keeps only ~256 ns.
inline std::pair<int32_t, uint32_t> secondsAndNanoseconds(double t) {
  double sec = std::floor(t);
  long long ns = std::llround((t - sec) * 1e9);
  if (ns >= 1000000000LL) {
    sec += 1.0;
    ns -= 1000000000LL;
  }
  return {static_cast<int32_t>(sec), static_cast<uint32_t>(ns)};
}

inline builtin_interfaces::msg::dds_::Duration_ durationOf(double seconds) {
  const auto [sec, nanosec] = secondsAndNanoseconds(seconds);
  builtin_interfaces::msg::dds_::Duration_ d;
  d.sec(sec);
  d.nanosec(nanosec);
  return d;
}

// The plan's start (the task's start_time; 0: none, executed on receipt) as a header stamp.
inline builtin_interfaces::msg::dds_::Time_ stampOf(const plan::Plan& p) {
  const auto [sec, nanosec] = secondsAndNanoseconds(p.task().start_time());
  builtin_interfaces::msg::dds_::Time_ stamp;
  stamp.sec(sec);
  stamp.nanosec(nanosec);
  return stamp;
}

}  // namespace momentum::transport
