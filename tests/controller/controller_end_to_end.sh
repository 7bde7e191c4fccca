#!/usr/bin/env bash
# The whole system as separate processes: momentumd plans, momentum-controller executes the
# plans it publishes on the simulated robot (4x real time) and reports; a task that starts
# "from the robot" is planned from the controller's rt/joint_states; the controller stopping, or
# killed mid-plan and restarted, leaves the daemon serving.
# usage: controller_end_to_end.sh MOMENTUMD MOMENTUM CONTROLLER DDS_PROBE CONFIG_DIR DOMAIN
set -u
daemon_bin=$1 cli=$2 controller_bin=$3 probe=$4 config=$5 domain=$6
profile=$config/fastdds/loopback.xml
source "$(dirname "$0")/../support/checks.sh"
submit() { "$cli" submit "$1" --domain "$domain" --profile "$profile" --timeout 600 > "$2" 2>&1; }

daemon_config "$config" "$profile" "$work/momentumd.pbtxt"
"$daemon_bin" --config "$work/momentumd.pbtxt" --domain "$domain" --daemon-id e2e-plan > "$work/daemon.log" 2>&1 &
daemon=$!; pids+=($daemon)
"$controller_bin" serve --domain "$domain" --profile "$profile" --realtime-factor 4 > "$work/controller.log" 2>&1 &
controller=$!; pids+=($controller)
"$probe" summaries "$domain" "$profile" 2 600 > "$work/summaries.out" 2>&1 &
probe_pid=$!; pids+=($probe_pid)
for _ in $(seq 100); do grep -q listening "$work/summaries.out" && grep -q ready "$work/controller.log" && break; sleep 0.1; done
sleep 1

# 1. A paper experiment, planned by the daemon and executed by the controller.
submit "$config/tasks/reach_single.pbtxt" "$work/first.out"
check "reach_single planned" "$work/first.out" "^reach_single: OK"
for _ in $(seq 600); do [ "$(grep -c tracking_summary "$work/summaries.out")" -ge 1 ] && break; sleep 0.1; done
check "executed and balanced, within 3 cm of the plan" "$work/summaries.out" \
  "^tracking_summary: balanced, max lean [0-9.]+ deg, ball [-0-9.e]+ [-0-9.e]+, final errors [0-2]\.[0-9]+ cm [0-2]\.[0-9]+ cm"

# 2. From where the robot is now: back to the neutral arms with the ball 0.3 m further on.
cat > "$work/from_robot.pbtxt" <<TASK
name: "from_robot"
intervals: 40
dt: 0.1
initial_state { from_robot: true }
base { x: 0.3 y: 0.5 weight_x: 100 weight_y: 100 }
balance { momentum_rate_linear { x: 0.01 y: 0.01 z: 0.01 } momentum_rate_angular { x: 0.1 y: 0.1 z: 0.1 } com_over_contact: 0.001 }
joint_acceleration_weight: 1
friction_coefficient: 0.8
terminal_weight: 10
TASK
submit "$work/from_robot.pbtxt" "$work/second.out"
check "planned from the robot's state" "$work/second.out" "^from_robot: OK"
wait "$probe_pid"
grep tracking_summary "$work/summaries.out" | sed -n 2p > "$work/second_summary"
check "second plan executed and balanced" "$work/second_summary" "^tracking_summary: balanced"
# The tf tree of the robot's state, as a late-joining ROS 2 tool sees it (23 URDF links: 7 across
# fixed joints on tf_static, the body, the ball and 14 arm links on tf).
"$probe" ros_graph "$domain" "$profile" 60 tf > "$work/tf.out" 2>&1
check "tf_static: the fixed joints" "$work/tf.out" "^tf_static: 7 transforms$"
check "tf: world to the body, the ball and the arms" "$work/tf.out" "^tf: 16 transforms, world -> Link_Body$"
# The ROS 2 graph (ros2 node list / node info): each process one node, its endpoints listed.
"$probe" ros_nodes "$domain" "$profile" 2 60 > "$work/nodes.out" 2>&1
check "ROS 2 node of the daemon" "$work/nodes.out" \
  "^ros node /e2e_plan: participant gid ok, user data enclave=/;, writers rr/momentum/get_planReply rr/momentum/plan/_action/cancel_goalReply rr/momentum/plan/_action/get_resultReply rr/momentum/plan/_action/send_goalReply rt/arm_controller/joint_trajectory rt/momentum/base_trajectory rt/momentum/joint_trajectory rt/momentum/plan/_action/feedback rt/momentum/plan/_action/status rt/momentum/plan_markers rt/momentum/plan_result rt/momentum/planner_status rt/momentum/progress rt/robot_description, readers rq/momentum/get_planRequest rq/momentum/plan/_action/cancel_goalRequest rq/momentum/plan/_action/get_resultRequest rq/momentum/plan/_action/send_goalRequest rt/momentum/cancel rt/momentum/client_liveliness rt/momentum/plan_request rt/momentum/planner_status rt/momentum/robot_state$"
check "ROS 2 node of the controller" "$work/nodes.out" \
  "^ros node /momentum_controller: participant gid ok, user data enclave=/;, writers rt/joint_states rt/momentum/robot_state rt/momentum/tracking_report rt/momentum/tracking_summary rt/tf rt/tf_static, readers rt/momentum/joint_trajectory$"
check "the ball went where the second plan said" "$work/second_summary" "ball 0\.(2[5-9]|3[0-4])[0-9]* 0\.(4[5-9]|5[0-4])"

# 3. The controller stops; the daemon is unaffected.
kill -TERM "$controller"; wait "$controller"; rc=$?
echo "controller exit $rc" > "$work/controller_rc"
check "controller exits 0 on SIGTERM" "$work/controller_rc" "^controller exit 0$"
sleep 1.5
submit "$work/from_robot.pbtxt" "$work/third.out"
check "without a controller, from_robot is refused with the reason" "$work/third.out" \
  "INVALID_REQUEST \(initial_state.from_robot: no robot state on rt/momentum/robot_state in the last second\)"
submit "$config/tasks/base_goal.pbtxt" "$work/fourth.out"
check "the daemon still plans" "$work/fourth.out" "^base_goal: OK"

# 4. A controller killed (-9) in the middle of executing a plan, then restarted: the daemon plans
# on throughout, and takes the new controller's state for a plan from the robot.
start_controller() {  # start_controller LOG REALTIME_FACTOR
  "$controller_bin" serve --domain "$domain" --profile "$profile" --realtime-factor "$2" > "$1" 2>&1 &
  controller=$!; pids+=($controller)
  for _ in $(seq 100); do grep -q ready "$1" && break; sleep 0.1; done
  sleep 1
}
start_controller "$work/controller2.log" 1
submit "$config/tasks/base_goal.pbtxt" "$work/fifth.out"
sleep 1  # a second into the 4 s plan, at real time
kill -KILL "$controller"; wait "$controller" 2> /dev/null
check "controller 2 was executing when killed" "$work/controller2.log" "plan [0-9]+ started"
submit "$config/tasks/reach_single.pbtxt" "$work/sixth.out"
check "the daemon plans after the controller was killed" "$work/sixth.out" "^reach_single: OK"
"$probe" summaries "$domain" "$profile" 1 600 > "$work/restart.out" 2>&1 &
probe_pid=$!; pids+=($probe_pid)
start_controller "$work/controller3.log" 4
# Until the daemon has matched the new controller's joint-state writer (a second or two; the
# refusal names the reason), from_robot is refused.
for _ in $(seq 10); do
  submit "$work/from_robot.pbtxt" "$work/seventh.out"
  grep -q "no robot state on rt/momentum/robot_state" "$work/seventh.out" || break
  sleep 1
done
check "from_robot planned from the restarted controller's state" "$work/seventh.out" "^from_robot: OK"
wait "$probe_pid"
check "the restarted controller executed it, balanced" "$work/restart.out" "^tracking_summary: balanced"
kill -TERM "$controller"; wait "$controller"
grep -c "status=" "$work/daemon.log" > "$work/jobs"
check "the daemon logged every job" "$work/jobs" "^([7-9]|1[0-6])$"
kill -TERM "$daemon"; wait "$daemon"; rc=$?
echo "daemon exit $rc" > "$work/daemon_rc"
check "the daemon exits 0 after it all" "$work/daemon_rc" "^daemon exit 0$"

if [ "$failures" -ne 0 ]; then
  echo "--- daemon"; cat "$work/daemon.log"
  for log in "$work"/controller*.log; do echo "--- $(basename "$log")"; cat "$log"; done
fi
finish
