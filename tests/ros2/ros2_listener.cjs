// A ROS 2 node of another implementation (@foxglove/ros2: RTPS in TypeScript), subscribing with
// its default QoS (reliable, transient-local) as Foxglove's ROS 2 connection does. Prints one line
// per topic for its first message and exits 0 once every topic has sent one, 1 at the timeout.
// usage: node ros2_listener.cjs DOMAIN TIMEOUT_S
"use strict";
const { parse } = require("@foxglove/rosmsg");
const { RosNode } = require("@foxglove/ros2");
const { getNetworkInterfaces, UdpSocketNode } = require("@foxglove/ros2/nodejs");
const { definitionOf } = require("./message_definitions.cjs");

require("./rtps_patches.cjs"); // before the stack is used

const first = (list) => (list.length > 0 ? list[0] : "none");
const describe = {
  "/robot_description": (m) => `${m.data.length} bytes, ${m.data.includes("<robot") ? "a URDF" : "not a URDF"}`,
  "/momentum/joint_trajectory": (m) =>
    `${m.joint_names.length} joints, first ${first(m.joint_names)}, ${m.points.length} points, frame ${m.header.frame_id}`,
  "/arm_controller/joint_trajectory": (m) =>
    `${m.joint_names.length} joints, first ${first(m.joint_names)}, ${m.points.length} points, ` +
    `${m.points.length > 0 ? m.points[m.points.length - 1].velocities.length : 0} velocities`,
  "/momentum/base_trajectory": (m) =>
    `joint ${first(m.joint_names)}, ${m.points.length} points, frame ${m.header.frame_id}`,
  "/momentum/plan_markers": (m) =>
    `${m.markers.length} markers, first action ${m.markers[0].action}, frame ${m.markers[m.markers.length - 1].header.frame_id}, ` +
    `path of ${m.markers[1].points.length} points, last ${m.markers[m.markers.length - 1].mesh_use_embedded_materials ? "bad" : "ok"}`,
  "/joint_states": (m) => `${m.name.length} joints, first ${first(m.name)}, ${m.position.length} positions`,
  "/tf": (m) => `${m.transforms.length} transforms, ${m.transforms.filter((t) => t.header.frame_id === "world").map((t) => "world -> " + t.child_frame_id).join(", ")}`,
  "/tf_static": (m) => `${m.transforms.length} transforms`,
};
const types = {
  "/robot_description": "std_msgs/msg/String",
  "/momentum/joint_trajectory": "trajectory_msgs/msg/JointTrajectory",
  "/arm_controller/joint_trajectory": "trajectory_msgs/msg/JointTrajectory",
  "/momentum/base_trajectory": "trajectory_msgs/msg/MultiDOFJointTrajectory",
  "/momentum/plan_markers": "visualization_msgs/msg/MarkerArray",
  "/joint_states": "sensor_msgs/msg/JointState",
  "/tf": "tf2_msgs/msg/TFMessage",
  "/tf_static": "tf2_msgs/msg/TFMessage",
};

async function main() {
  const [domain, timeout] = process.argv.slice(2).map(Number);
  const node = new RosNode({
    name: "momentum_test_listener",
    domainId: domain,
    udpSocketCreate: UdpSocketNode.Create,
    getNetworkInterfaces,
  });
  await node.start();
  const pending = new Set(Object.keys(types));
  const finish = async (code) => {
    for (const topic of pending) console.log(`${topic.slice(1)}: nothing within ${timeout} s`);
    await node.shutdown();
    process.exit(code);
  };
  for (const [topic, dataType] of Object.entries(types)) {
    const subscription = node.subscribe({ topic, dataType, msgDefinition: parse(definitionOf(dataType), { ros2: true }) });
    subscription.on("message", (_time, message) => {
      if (!pending.delete(topic)) return;
      console.log(`${topic.slice(1)}: ${describe[topic](message)}`);
      if (pending.size === 0) void finish(0);
    });
  }
  console.log("listening");
  setTimeout(() => void finish(1), timeout * 1000);
}

void main();
