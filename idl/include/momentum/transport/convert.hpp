#pragma once
// Between the DDS wire types (idl/momentum_msgs.idl) and the protobuf task and plan messages that
// the planner and the files use. Field for field; no validation here (the planner validates).
#include "momentum/model/model.hpp"
#include "momentum/plan.pb.h"
#include "momentum/task.pb.h"
#include "momentum_msgs.h"
#include "trajectory_msgs.h"

namespace momentum::transport {

namespace wire = momentum_msgs::msg::dds_;

wire::TaskSpec_ toWire(const task::Task& task);
task::Task fromWire(const wire::TaskSpec_& spec);

wire::PlanResult_ toWire(const plan::Plan& plan);
plan::Plan fromWire(const wire::PlanResult_& result);

// A plan as ROS 2's trajectory_msgs/JointTrajectory: one point per knot over all 19 coordinates
// (ball_x, ball_y in m; lean_x, lean_y, yaw and the arm joints in rad), effort = the actuator input
// of each coordinate (0 for the unactuated lean). header.stamp is zero, which ROS 2 trajectory
// consumers take as "start on receipt"; frame_id is "world", the planner's inertial frame {I}.
trajectory_msgs::msg::dds_::JointTrajectory_ toJointTrajectory(const plan::Plan& plan, const Model& model);

}  // namespace momentum::transport
