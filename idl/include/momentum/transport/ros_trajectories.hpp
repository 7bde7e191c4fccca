#pragma once
// A plan as the ROS 2 trajectory messages its consumers take. header.stamp is zero, which ROS 2
// trajectory consumers take as "start on receipt"; header.frame_id is "world", the planner's
// inertial frame {I}. One point per knot, time_from_start the knot's time.
#include "momentum/model/model.hpp"
#include "momentum/plan.pb.h"
#include "trajectory_msgs.h"

namespace momentum::transport {

// The whole-body reference momentum-controller tracks: all 19 planner coordinates (ball_x, ball_y
// in m; lean_x, lean_y, yaw and the arm joints in rad), effort = the actuator input of each
// coordinate (0 for the unactuated lean). Not for ros2_control: three of its names are not URDF
// joints.
trajectory_msgs::msg::dds_::JointTrajectory_ toJointTrajectory(const plan::Plan& plan, const Model& model);

// The arms as a ros2_control joint_trajectory_controller takes them: the URDF's arm joint names,
// positions, velocities and accelerations; effort (the planned joint torques, N m) only with_effort,
// for a controller with the effort command interface (Humble's controller refuses any effort field,
// Jazzy's unless it commands effort). Throws std::invalid_argument when the plan is not of this
// model.
trajectory_msgs::msg::dds_::JointTrajectory_ toArmTrajectory(const plan::Plan& plan, const Model& model,
                                                             bool with_effort);

// The base as one multi-DOF joint named after the body link: the pose of the body frame in "world"
// (translation the ball's centre, rotation the lean and yaw angles, Rx(lean_x) Ry(lean_y) Rz(yaw)),
// its twist and its acceleration (linear of the ball's centre, angular of the body), both in
// "world" axes. Throws std::invalid_argument when the plan is not of this model.
trajectory_msgs::msg::dds_::MultiDOFJointTrajectory_ toBaseTrajectory(const plan::Plan& plan, const Model& model);

}  // namespace momentum::transport
