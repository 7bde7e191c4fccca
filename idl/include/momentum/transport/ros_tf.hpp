#pragma once
// The robot's tf tree as ROS 2 tools expect it from robot_state_publisher: "world" → the URDF's root
// link (the body, its pose from the ball position, lean and yaw), then every link from its URDF
// parent link. rt/tf_static carries the transforms across fixed joints (they never change), rt/tf
// the others (world → body, the floating ball, the arm joints).
#include <cstdint>

#include "momentum/model/data.hpp"
#include "momentum/model/model.hpp"
#include "tf2_msgs.h"

namespace momentum::transport {

// Stamps are ROS time (seconds and nanoseconds since the epoch).
struct RosStamp {
  int32_t sec = 0;
  uint32_t nanosec = 0;
};

// A pose as geometry_msgs/Transform (quaternion x, y, z, w).
geometry_msgs::msg::dds_::Transform_ toRosTransform(const Vector3& translation, const Eigen::Quaterniond& rotation);

// The transforms of one part of the tree from the frame poses of `data` (after forwardKinematics).
// Reuses out's storage when the part has not changed size.
void fillTransforms(const Model& model, const Data& data, bool fixed_joints, RosStamp stamp,
                    tf2_msgs::msg::dds_::TFMessage_* out);

}  // namespace momentum::transport
