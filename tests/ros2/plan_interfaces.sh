#!/usr/bin/env bash
# momentumd's GetPlan service and Plan action driven by a ROS 2 client of another implementation
# (ros2_plan_client.cjs, on @foxglove/rtps) on the wire as rmw_fastrtps lays out services and
# actions: a service call answered with its plan, a goal planned (accepted, result SUCCEEDED with its plan), an invalid goal (accepted, ABORTED
# with the reason), a long goal whose feedback arrives and which is cancelled while it runs
# (CANCELED), a cancel for an unknown goal (ERROR_UNKNOWN_GOAL_ID), and the states on the status
# topic. In a private network namespace with multicast loopback, as foxglove_node.sh.
# usage: plan_interfaces.sh MOMENTUMD CONFIG_DIR NODE_DIR DOMAIN
set -u
if [ -z "${MOMENTUM_IN_NETNS:-}" ]; then
  exec env MOMENTUM_IN_NETNS=1 unshare --net "$0" "$@"
fi
ip link set lo up && ip link set lo multicast on && ip route add 224.0.0.0/4 dev lo || {
  echo "FAIL cannot set up the loopback with multicast in the network namespace"; exit 1; }
daemon_bin=$1 config=$2 node_dir=$3 domain=$4
source "$(dirname "$0")/../support/checks.sh"

daemon_config "$config" "" "$work/momentumd.pbtxt"
"$daemon_bin" --config "$work/momentumd.pbtxt" --domain "$domain" --daemon-id action-test --workers 1 > "$work/daemon.log" 2>&1 &
pids+=($!)
for _ in $(seq 300); do grep -q ready "$work/daemon.log" && break; sleep 0.1; done

# 600 s: the long goal is cancelled after its first feedback; the planned goal takes seconds under ASan.
node "$node_dir/ros2_plan_client.cjs" "$domain" ${CLIENT_TIMEOUT:-600} > "$work/client.out" 2>&1
echo "client exit $?" >> "$work/client.out"

check "the client ran to its end" "$work/client.out" "^client exit 0$"
check "the service and action servers found (their request readers and reply writers)" "$work/client.out" "^server available$"
check "the GetPlan service: a call answered with its plan, the reply correlated to the client's reader" "$work/client.out" \
  "^get_plan: result=OK client_id=ros2_service knots=41 reply to our reader \(seq 1\)$"
check "a goal accepted, the reply correlated to the client's reader" "$work/client.out" \
  "^reach: send_goal accepted=true stamp=set reply to our reader \(seq 1\)$"
check "its result: SUCCEEDED with the plan" "$work/client.out" \
  "^reach: get_result status=SUCCEEDED result=OK request_id=the goal id client_id=ros2_action knots=41 "
check "an invalid goal accepted" "$work/client.out" "^invalid: send_goal accepted=true"
check "and ABORTED with the reason" "$work/client.out" \
  '^invalid: get_result status=ABORTED result=INVALID_REQUEST .* message="intervals must be in \[2, 1000\], got 1"$'
check "the long goal's feedback" "$work/client.out" "^long: feedback received, state RUNNING"
check "its cancel accepted (ERROR_NONE, the goal canceling)" "$work/client.out" \
  "^long: cancel_goal return_code=0 canceling=the goal$"
check "its result: CANCELED" "$work/client.out" "^long: get_result status=CANCELED result=CANCELLED "
check "a cancel for an unknown goal: ERROR_UNKNOWN_GOAL_ID" "$work/client.out" "^unknown: cancel_goal return_code=2$"
check "status topic: the planned goal" "$work/client.out" "^reach: status topic (ACCEPTED -> )?(EXECUTING -> )?SUCCEEDED$"
check "status topic: the invalid goal" "$work/client.out" "^invalid: status topic ABORTED$"
check "status topic: the cancelled goal" "$work/client.out" "^long: status topic (ACCEPTED -> )?EXECUTING -> CANCELING -> CANCELED$"
check "the daemon logged the cancel" "$work/daemon.log" "client=ros2_action cancel requested while running"
if [ "$failures" -ne 0 ]; then echo "--- daemon.log"; tail -30 "$work/daemon.log"; fi
finish
