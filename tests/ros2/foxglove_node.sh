#!/usr/bin/env bash
# A ROS 2 node of another implementation sees Momentum as ROS 2 tools do: @foxglove/ros2 (the RTPS
# stack of Foxglove's ROS 2 connection) with its default QoS (reliable, transient-local) and
# multicast discovery, against momentumd and momentum-controller on Fast DDS's default transports
# (as ROS 2's rmw_fastrtps: multicast discovery, no profile). Everything runs in a private network
# namespace whose only interface is a multicast-capable loopback, so no other test or host meets it.
# The listener joins after both have started: the URDF and tf_static it gets were written before it
# matched; the plans and the joint states and tf it gets are written after.
# usage: foxglove_node.sh MOMENTUMD MOMENTUM CONTROLLER CONFIG_DIR NODE_DIR DOMAIN
set -u
if [ -z "${MOMENTUM_IN_NETNS:-}" ]; then
  # Root is needed for the namespace (CI runs as root); a failure here is a failure, not a skip.
  exec env MOMENTUM_IN_NETNS=1 unshare --net "$0" "$@"
fi
ip link set lo up && ip link set lo multicast on && ip route add 224.0.0.0/4 dev lo || {
  echo "FAIL cannot set up the loopback with multicast in the network namespace"; exit 1; }
daemon_bin=$1 cli=$2 controller_bin=$3 config=$4 node_dir=$5 domain=$6
source "$(dirname "$0")/../support/checks.sh"

daemon_config "$config" "" "$work/momentumd.pbtxt"
"$daemon_bin" --config "$work/momentumd.pbtxt" --domain "$domain" --daemon-id ros2-test > "$work/daemon.log" 2>&1 &
pids+=($!)
"$controller_bin" serve --domain "$domain" --profile "" --realtime-factor 4 > "$work/controller.log" 2>&1 &
pids+=($!)
for _ in $(seq 300); do grep -q ready "$work/daemon.log" && grep -q ready "$work/controller.log" && break; sleep 0.1; done
sleep 2  # both have written their descriptions before the listener exists

# 180 s: every topic arrives within 20 s under ASan; a topic that never comes (tf_static once, in a CI
# run of 2026-12-18) should not hold the suite for 10 minutes.
node "$node_dir/ros2_listener.cjs" "$domain" 180 > "$work/listener.out" 2>&1 &
listener=$!; pids+=($listener)
for _ in $(seq 300); do grep -q listening "$work/listener.out" && break; sleep 0.1; done
sleep 2
"$cli" submit "$config/tasks/reach_single.pbtxt" --domain "$domain" --profile "" --timeout 600 > "$work/submit.out" 2>&1
check "reach_single planned" "$work/submit.out" "^reach_single: OK"
wait "$listener"
echo "listener exit $?" >> "$work/listener.out"

check "every topic arrived" "$work/listener.out" "^listener exit 0$"
check "robot_description, written before the listener joined" "$work/listener.out" \
  "^robot_description: [0-9]+ bytes, a URDF$"
check "tf_static, written before the listener joined" "$work/listener.out" "^tf_static: 7 transforms$"
check "the whole-body plan" "$work/listener.out" \
  "^momentum/joint_trajectory: 19 joints, first ball_x, 41 points, frame world$"
check "the arms' plan" "$work/listener.out" \
  "^arm_controller/joint_trajectory: 14 joints, first JLA1, 41 points, 14 velocities$"
check "the base's plan" "$work/listener.out" "^momentum/base_trajectory: joint Link_Body, 41 points, frame world$"
check "the plan's markers (paths and goals), decoded by another implementation" "$work/listener.out" \
  "^momentum/plan_markers: 6 markers, first action 3, frame world, path of 41 points, last ok$"
check "joint states: the URDF's arm joints" "$work/listener.out" "^joint_states: 14 joints, first JLA1, 14 positions$"
check "tf" "$work/listener.out" "^tf: 16 transforms, world -> Link_Body$"
if [ "$failures" -ne 0 ]; then
  for f in daemon.log controller.log; do echo "--- $f"; tail -20 "$work/$f"; done
fi
finish
