#!/usr/bin/env bash
# The whole system as separate processes: momentumd plans, momentum-controller executes the
# plans it publishes on the simulated robot (4x real time) and reports; a task that starts
# "from the robot" is planned from the controller's rt/joint_states; the controller stopping
# leaves the daemon serving.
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
knots: 40
dt: 0.1
initial_state { from_robot: true }
base { x: 0.3 y: 0.5 weight_x: 100 weight_y: 100 }
balance { momentum_rate_linear { x: 0.01 y: 0.01 z: 0.01 } momentum_rate_angular { x: 0.1 y: 0.1 z: 0.1 } com_over_contact: 0.001 }
joint_acceleration_weight: 1
friction_coefficient: 0.8
terminal_weight: 100
TASK
submit "$work/from_robot.pbtxt" "$work/second.out"
check "planned from the robot's state" "$work/second.out" "^from_robot: OK"
wait "$probe_pid"
grep tracking_summary "$work/summaries.out" | sed -n 2p > "$work/second_summary"
check "second plan executed and balanced" "$work/second_summary" "^tracking_summary: balanced"
check "the ball went where the second plan said" "$work/second_summary" "ball 0\.(2[5-9]|3[0-4])[0-9]* 0\.(4[5-9]|5[0-4])"

# 3. The controller stops; the daemon is unaffected.
kill -TERM "$controller"; wait "$controller"; rc=$?
echo "controller exit $rc" > "$work/controller_rc"
check "controller exits 0 on SIGTERM" "$work/controller_rc" "^controller exit 0$"
sleep 1.5
submit "$work/from_robot.pbtxt" "$work/third.out"
check "without a controller, from_robot is refused with the reason" "$work/third.out" \
  "INVALID_REQUEST \(initial_state.from_robot: no robot state on rt/joint_states in the last second\)"
submit "$config/tasks/base_goal.pbtxt" "$work/fourth.out"
check "the daemon still plans" "$work/fourth.out" "^base_goal: OK"
kill -TERM "$daemon"; wait "$daemon"

if [ "$failures" -ne 0 ]; then echo "--- daemon"; cat "$work/daemon.log"; echo "--- controller"; cat "$work/controller.log"; fi
finish
