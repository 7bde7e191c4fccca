#!/usr/bin/env bash
# Re-planning through the real processes: every plan solved by momentumd (its own process, over
# DDS, through the client library), executed by momentum-controller's closed loop on the simulated
# robot with the plant's torque and drive limits on:
# 1. lock-step, every solve taken to last no time (nothing depends on the machine's speed): a push
#    of 150 N for 0.2 s mid-reach is recovered (balanced, within 2 cm of the goal), every re-plan
#    used; and the right hand's goal moving 30 cm is followed to within 2 cm;
# 2. the wall clock (the plant at real time while momentumd solves): the robot stays balanced and
#    reaches its goal whether or not the re-plans come in time (a late one is dropped, never
#    executed late; one out of its budget, 85 % of the period, is not OK and not used), and the
#    summary counts what came and when;
# 3. steered from another process (momentum loop-goal / loop-cancel on rt/momentum/loop_goal), in
#    lock-step paced at real time: a goal naming an unknown end effector is refused and said so, one
#    for another loop is ignored, the right hand's goal moved 30 cm is taken and reached within 2 cm;
#    a cancel stops the re-plans and the robot balances in place;
# 4. `momentum mpc` runs the same loop (wall clock, live status line) from the planner's CLI;
# 5. no daemon: a one-line error, no hang.
# usage: replan_daemon.sh MOMENTUMD CONTROLLER MOMENTUM CONFIG_DIR DOMAIN
set -u
daemon_bin=$1 controller_bin=$2 momentum_bin=$3 config=$4 domain=$5
profile=$config/fastdds/loopback.xml
source "$(dirname "$0")/../support/checks.sh"

start_daemon "$daemon_bin" "$config" "$profile" "$domain" planner 1
task=$work/reach_single.pbtxt
{ cat "$config/tasks/reach_single.pbtxt"; echo "solver { time_budget: 600 }"; } > "$task"
# replan RATE ARGS...
replan() {
  local rate=$1; shift
  "$controller_bin" replan "$task" --daemon --domain "$domain" --profile "$profile" --wait-for-daemon 120 \
    --intervals 20 --rate "$rate" "$@" 2>&1 | grep -v Warning
}

replan 10 --solve-time 0 --push 1.0,0.2,150,0,0 > "$work/push.out"
check "pushed 150 N, re-planned by momentumd at 10 Hz: balanced, within 2 cm of the goal" "$work/push.out" \
  "re-planned: balanced at 6\.00 s.* right [01]\.[0-9]+ cm from its goal"
check "every re-plan came from momentumd and was used" "$work/push.out" \
  "re-plans ([0-9]+): \1 used, 0 late, 0 not OK.*momentumd planner, lock-step"
replan 5 --solve-time 0 --move-goal right,0.5,-0.3,0,0,0.5 > "$work/move.out"
check "the moving goal followed to within 2 cm" "$work/move.out" "re-planned: balanced .* right [01]\.[0-9]+ cm from its goal"

replan 10 --wall-clock --duration 5 --hold-after 0 > "$work/wall.out"
check "wall clock: balanced, within 2 cm of the goal" "$work/wall.out" "re-planned: balanced at 5\.00 s.* right [01]\.[0-9]+ cm from its goal"
check "wall clock: every answer counted as used, late or not OK (out of its budget)" "$work/wall.out" \
  "re-plans [1-9][0-9]*: [0-9]+ used, [0-9]+ late, [0-9]+ not OK.*answered after p50 [0-9.]+ p95 [0-9.]+ ms \(momentumd planner, wall clock\)"

"$momentum_bin" mpc "$task" --domain "$domain" --profile "$profile" --wait-for-daemon 120 --intervals 20 --duration 3 \
  --hold-after 0 2>&1 | grep -v Warning > "$work/mpc.out"
check "momentum mpc: the loop through momentumd at the wall clock, with its live status line" "$work/mpc.out" \
  "^t 1\.0 s: [0-9]+ plans used"
check "momentum mpc: balanced, its summary" "$work/mpc.out" "re-planned: balanced at 3\.00 s.*\(momentumd planner, wall clock\)"

sed 's/name: "right"/name: "tail"/' "$task" > "$work/unknown.pbtxt"
sed 's/position { x: 0.3 y: 1.0 z: 1.0 }/position { x: 0.0 y: 1.0 z: 1.0 }/' "$task" > "$work/moved.pbtxt"
steer() { "$momentum_bin" "$@" --domain "$domain" --profile "$profile" --timeout 120 >> "$work/steer_cli.out" 2>&1; }
replan 10 --solve-time 0 --realtime-factor 1 --duration 20 --loop-id steered > "$work/steered.out" &
steered=$!
steer loop-goal steered "$work/unknown.pbtxt"
steer loop-goal other "$work/moved.pbtxt"
steer loop-goal steered "$work/moved.pbtxt"
wait "$steered"
check "steered: the unknown end effector refused, named" "$work/steered.out" \
  "goals refused: end_effectors\[0\]: unknown end effector 'tail'"
check "steered: the moved goal taken and reached within 2 cm, the other loop's ignored" "$work/steered.out" \
  "re-planned: balanced at 20\.00 s.* right [01]\.[0-9]+ cm from its goal.*goals from another process: 1 taken, 1 refused"
replan 10 --solve-time 0 --realtime-factor 1 --duration 8 --loop-id cancelled > "$work/cancelled.out" &
cancelled=$!
steer loop-cancel cancelled
wait "$cancelled"
check "cancelled: balanced in place, no more re-plans" "$work/cancelled.out" \
  "re-planned: balanced at 8\.00 s.*cancelled at [0-9.]+ s, held in place"
"$momentum_bin" loop-cancel nobody --domain "$domain" --profile "$profile" --timeout 1 > "$work/no_loop.out" 2>&1
check "no loop listening: named" "$work/no_loop.out" "no re-planning loop listens on domain $domain"

kill -TERM "${pids[0]}"; wait "${pids[0]}" 2>/dev/null
"$controller_bin" replan "$task" --daemon --domain "$domain" --profile "$profile" --wait-for-daemon 2 \
  > "$work/none.out" 2>&1
check "no daemon: named" "$work/none.out" "no momentumd answered on domain $domain within 2000 ms"
finish
