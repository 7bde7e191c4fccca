#pragma once
// Between the DDS wire types (idl/momentum_msgs/msg/*.msg) and the protobuf task and plan messages that
// the planner and the files use. Field for field; no validation here (the planner validates).
#include "momentum/model/model.hpp"
#include "momentum/plan.pb.h"
#include "momentum/task.pb.h"
#include "momentum_msgs.h"

namespace momentum::transport {

namespace wire = momentum_msgs::msg::dds_;

wire::TaskSpec_ toWire(const task::Task& task);
task::Task fromWire(const wire::TaskSpec_& spec);

wire::PlanResult_ toWire(const plan::Plan& plan);
plan::Plan fromWire(const wire::PlanResult_& result);

}  // namespace momentum::transport
