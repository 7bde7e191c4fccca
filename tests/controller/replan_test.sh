#!/usr/bin/env bash
# Re-planning on the simulated robot (momentum-controller replan), in lock-step with every solve
# taken to last a fixed time, so that nothing depends on the machine's speed; the plant's torque
# and drive limits on (the shipped config):
# 1. the right hand's goal moves 30 cm at 0.5 m/s mid-reach: executed offline, the robot ends near
#    the old goal (> 20 cm from the new one); re-planned at 5 Hz it ends within 2 cm of the new one,
#    every plan used; at 10 Hz within 0.5 cm of it with the shrinking horizon (every re-plan
#    ending at the task's end), within 2 cm with a receding one (the task's horizon from every
#    re-plan: 1-2 cm before the tasks' jerk cost, 0.53 cm with it);
# 2. plans that take longer than the period are stale: all dropped, none executed, so the robot
#    moves as offline; or, with no plan taking over for 1 s, it balances in place from then on;
# 3. a push of 150 N for 0.2 s on the body mid-reach: offline the robot is off its plan by 1 cm rms;
#    re-planned at 10 Hz from the base's measured state, within 0.3 cm of the plans it executes;
# 4. an unmodelled 3 kg payload in the right hand: offline the hand ends > 20 cm from its goal;
#    re-planned with the payload estimated from the robot's motion, within 2 cm, the plans made
#    with 3 kg (±0.15) in the hand and nothing else; the re-plan after the payload is found is
#    stamped ahead (model_change_lead), so it takes over even when every solve outlasts the period;
#    without the estimate, more than 2 cm off;
# 5. bad flags get one-line errors naming what is wrong.
# usage: replan_test.sh CONTROLLER CONFIG_DIR
set -u
controller_bin=$1 config=$2
source "$(dirname "$0")/../support/checks.sh"
# A CPU budget that also holds under the sanitizers (the default is 10 s).
task=$work/reach_single.pbtxt
{ cat "$config/tasks/reach_single.pbtxt"; echo "solver { time_budget: 600 }"; } > "$task"
# replan RATE ARGS...
replan() { local rate=$1; shift; "$controller_bin" replan "$task" --intervals 20 --rate "$rate" "$@" 2>&1 | grep -v Warning; }
move=(--move-goal right,0.5,-0.3,0,0,0.5)

replan 5 --offline "${move[@]}" > "$work/offline.out"
check "offline: balanced, the plan does not follow the goal" "$work/offline.out" \
  "offline: balanced .* right (2[0-9]|3[0-9])\.[0-9]+ cm from its goal"
replan 5 --solve-time 0 "${move[@]}" > "$work/replanned.out"
check "re-planned: balanced, within 2 cm of the moved goal" "$work/replanned.out" \
  "re-planned: balanced .* right [01]\.[0-9]+ cm from its goal"
check "re-planned: every re-plan used, at 5 Hz over 6 s" "$work/replanned.out" "re-plans 29: 29 used, 0 late, 0 not OK"

replan 10 --solve-time 0 "${move[@]}" > "$work/shrinking.out"
check "shrinking horizon (the default): the moved goal reached to within 0.5 cm" "$work/shrinking.out" \
  "re-planned: balanced .* right 0\.[0-4][0-9] cm from its goal"
replan 10 --solve-time 0 --shrink-to 0 "${move[@]}" > "$work/receding.out"
check "receding horizon: balanced, within 2 cm of the moved goal" "$work/receding.out" \
  "re-planned: balanced .* right [01]\.[0-9]+ cm from its goal"

replan 5 --solve-time 0.3 --hold-after 0 "${move[@]}" > "$work/stale.out"
check "stale plans: every one dropped" "$work/stale.out" "re-plans [0-9]+: 0 used, [1-9][0-9]* late"
check "stale plans: none executed (as offline)" "$work/stale.out" "right (2[0-9]|3[0-9])\.[0-9]+ cm from its goal"
replan 5 --solve-time 0.3 --hold-after 1 "${move[@]}" > "$work/held.out"
check "no plan on time for 1 s: the robot balances in place" "$work/held.out" \
  "re-planned: balanced at 6\.00 s.*0 used.*held in place without a plan from 1\.0[0-9] s"

push=(--push 1.0,0.2,150,0,0)
replan 10 --offline "${push[@]}" > "$work/push_offline.out"
check "pushed 150 N mid-reach, offline: the robot is off its plan by >= 0.5 cm rms" "$work/push_offline.out" \
  "offline: balanced .*rms (0\.[5-9]|[1-9])[0-9.]* cm from its plan"
replan 10 --solve-time 0 "${push[@]}" > "$work/push.out"
check "pushed, re-planned at 10 Hz from the base's state: balanced, within 0.3 cm rms of its plans" "$work/push.out" \
  "re-planned: balanced at 6\.00 s.*rms 0\.[0-2][0-9] cm from its plan"
check "pushed, re-planned: recovered, the hand within 1 cm of its goal for good" "$work/push.out" \
  "re-planned: balanced at 6\.00 s.* right 0\.[0-9]+ cm from its goal.* settled at [0-5]\.[0-9]+ s"

payload=(--mass-error toolR,3)
replan 10 --offline "${payload[@]}" > "$work/payload_offline.out"
check "3 kg in the hand, offline: > 20 cm from the goal" "$work/payload_offline.out" \
  "offline: balanced .* right ([2-9][0-9])\.[0-9]+ cm from its goal"
replan 10 --solve-time 0 "${payload[@]}" > "$work/payload.out"
check "3 kg in the hand, re-planned with the estimate: balanced, within 2 cm" "$work/payload.out" \
  "re-planned: balanced .* right [01]\.[0-9]+ cm from its goal"
check "3 kg in the hand: the plans made with 2.85-3.15 kg in it, nothing else" "$work/payload.out" \
  "planned with toolR \+(2\.(8[5-9]|9[0-9])|3\.(0[0-9]|1[0-5])) kg \(estimator"
# The re-plan after the payload is found is solved cold and stamped 0.4 s ahead: with every solve
# taking 0.2 s, twice the period, it alone takes over (the others are stale).
replan 10 --solve-time 0.2 "${payload[@]}" > "$work/payload_lead.out"
check "3 kg in the hand, solves of twice the period: the payload's re-plan alone takes over" "$work/payload_lead.out" \
  "re-plans [0-9]+: 1 used, [1-9][0-9]* late, 0 not OK"
check "and is made with the payload" "$work/payload_lead.out" "planned with toolR \+[23]\.[0-9]+ kg"
replan 10 --solve-time 0 --no-estimate-mass "${payload[@]}" > "$work/payload_unestimated.out"
check "3 kg in the hand, re-planned without the estimate: > 2 cm off" "$work/payload_unestimated.out" \
  "re-planned: balanced .* right ([2-9]|[1-9][0-9])\.[0-9]+ cm from its goal"

"$controller_bin" replan "$task" --move-goal right,0.5,x,0,0,0.5 > "$work/bad_number.out" 2>&1
check "a bad number is named" "$work/bad_number.out" "--move-goal: 'x' in 'right,0.5,x,0,0,0.5' is not a finite number"
"$controller_bin" replan "$task" --move-goal right,0.5,0,0,0,0 > "$work/bad_speed.out" 2>&1
check "a zero speed is refused" "$work/bad_speed.out" "--move-goal needs NAME,START,DX,DY,DZ,SPEED \(SPEED > 0\)"
"$controller_bin" replan "$task" --mass-error Link_Nowhere,3 > "$work/bad_link.out" 2>&1
check "an unknown link is named" "$work/bad_link.out" "simulation.mass_errors: mass change of 'Link_Nowhere': the robot has no such link"
"$controller_bin" replan "$task" --mass-error toolR,-3 > "$work/bad_mass.out" 2>&1
check "a negative mass is refused" "$work/bad_mass.out" "added_mass must be in \[0, 1000\] kg"
finish
