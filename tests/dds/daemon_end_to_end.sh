#!/usr/bin/env bash
# momentumd and clients as separate processes over DDS (loopback UDP, a domain of this test's own):
# the paper's experiments end to end, bad requests answered while good ones keep succeeding,
# concurrent clients each receiving their own plan, the ROS 2 JointTrajectory, garbage on the request
# topic, cancel, queue overflow → BUSY, SIGTERM during a job, two daemons sharing the load, and a
# daemon killed mid-job whose request the client moves to the other, and rolling restarts (the new
# daemon started before or after the old one stops).
# usage: daemon_end_to_end.sh MOMENTUMD MOMENTUM CONFIG_DIR DOMAIN DDS_PROBE
set -u
daemon_bin=$1 cli=$2 config=$3 domain=$4 probe=$5
profile=$config/fastdds/loopback.xml
source "$(dirname "$0")/../support/checks.sh"
transport_tasks "$config"


start_daemon() {  # start_daemon CONFIG LOG [args]
  local cfg=$1 log=$2; shift 2
  "$daemon_bin" --config "$cfg" --domain "$domain" "$@" > "$log" 2>&1 &
  daemon_pid=$!
  pids+=("$daemon_pid")
}

submit() {  # submit TASK OUT [args]
  local task=$1 out=$2; shift 2
  "$cli" submit "$task" --domain "$domain" --timeout 600 "$@" > "$out" 2>&1
}

daemon_config "$config" "$config/fastdds/loopback.xml" "$work/momentumd.pbtxt"

# 1. The three experiments, then a bad request, then a good one again.
start_daemon "$work/momentumd.pbtxt" "$work/daemon.log" --workers 2 --daemon-id e2e-a
"$cli" status --domain "$domain" > "$work/status" 2>&1
check "status lists the daemon" "$work/status" "^e2e-a v.*workers 0/2"
"$probe" trajectory "$domain" "$profile" 600 > "$work/trajectory.out" 2>&1 &
probe_pid=$!
for _ in $(seq 100); do grep -q listening "$work/trajectory.out" && break; sleep 0.1; done
sleep 1  # let the probe's reader be discovered
for t in reach_single reach_double base_goal; do
  submit "$work/tasks/$t.pbtxt" "$work/$t.out" -o "$work/$t.json"
  check "$t over DDS" "$work/$t.out" "^$t: OK \(Solve_Succeeded\)"
done
wait "$probe_pid"
check "plan published as a ROS 2 JointTrajectory" "$work/trajectory.out" \
  "^joint_trajectory: 19 joints, 41 points, frame world, first joint ball_x, last point at 4 s 0 ns, 19 positions, 19 efforts"
# A reader that joins after the plans were sent, transient-local as RViz's and @foxglove/ros2's:
# it gets the last one.
"$probe" trajectory "$domain" "$profile" 60 late > "$work/late_trajectory.out" 2>&1
check "a late transient-local reader gets the last plan" "$work/late_trajectory.out" \
  "^joint_trajectory: 19 joints, 41 points, frame world"
# The same plan for ros2_control (the URDF's 14 arm joints, no effort by default) and the base.
"$probe" ros_trajectories "$domain" "$profile" 60 > "$work/ros_trajectories.out" 2>&1
check "arm trajectory for a joint_trajectory_controller" "$work/ros_trajectories.out" \
  "^arm_trajectory: 14 joints, 41 points, first joint JLA1, last joint JRA7, 14 positions, 14 velocities, 14 accelerations, 0 efforts"
check "base trajectory of the body link" "$work/ros_trajectories.out" \
  "^base_trajectory: joint Link_Body, 41 points, frame world, last z 0.1[0-9]* m, last rotation norm 1$"
check "the plan's markers for RViz (a late transient-local reader)" "$work/ros_trajectories.out" \
  "^plan_markers: [5-9] markers, frame world, first action 3, path of 41 points$"
"$probe" ros_graph "$domain" "$profile" 60 > "$work/ros_graph.out" 2>&1
check "robot_description for late readers" "$work/ros_graph.out" "^robot_description: [0-9]+ bytes, a URDF"
check "progress reported while it ran" "$work/reach_double.out" "^running on e2e-a: iteration"
check_count "plan file has 41 knots" "$work/base_goal.json" '"qdd":' 41
printf 'name: "bad"\nintervals: 1\ndt: 0.1\n' > "$work/bad.pbtxt"
submit "$work/bad.pbtxt" "$work/bad.out"
check "bad request → INVALID_REQUEST" "$work/bad.out" "^bad: INVALID_REQUEST \(intervals must be in \[2, 1000\], got 1\)"
printf 'name: "nan"\nintervals: 40\ndt: 0.1\nend_effectors { name: "left" position { x: nan } }\n' > "$work/nan.pbtxt"
submit "$work/nan.pbtxt" "$work/nan.out"
check "NaN goal → INVALID_REQUEST" "$work/nan.out" "INVALID_REQUEST \(end_effectors\[0\].position.x is not finite\)"
{ cat "$work/tasks/base_goal.pbtxt"; echo "solver { time_budget: 3601 }"; } > "$work/greedy.pbtxt"
submit "$work/greedy.pbtxt" "$work/greedy.out"
check "a budget above the daemon's maximum → INVALID_REQUEST, named" "$work/greedy.out" \
  "^base_goal: INVALID_REQUEST \(solver.time_budget 3601.0* s is above this daemon's max_time_budget of 3600.0* s\)"
"$probe" garbage "$domain" "$profile" > "$work/garbage.out" 2>&1
"$probe" oversized "$domain" "$profile" > "$work/oversized.out" 2>&1
check "garbage written to the request topic" "$work/garbage.out" "^garbage samples sent: [1-9]"
check "oversized request written" "$work/oversized.out" "^oversized request sent: yes"
submit "$work/tasks/base_goal.pbtxt" "$work/after_bad.out"
check "still serving after bad requests and garbage" "$work/after_bad.out" "^base_goal: OK"
check "garbage dropped with a log line" "$work/daemon.log" "dropped [0-9]+ malformed sample\(s\) on rt/momentum/plan_request"
check "oversized request rejected" "$work/daemon.log" "id=oversized-1 client=dds_probe status=INVALID_REQUEST reason=\"name is 1048576 characters long"

# Cancel: a running job stops with CANCELLED. The job is one that cannot end on its own before the
# cancel: 1,000 intervals do not converge within their 8 s budget (a 40-knot reach_double solved in
# under 0.4 s, before the cancel came).
# The long job without the tasks' jerk cost, which makes it converge in fewer iterations:
# as long as these checks were sized for.
{ grep -v "^intervals:\|^dt:\|^joint_jerk_weight:" "$work/tasks/reach_double.pbtxt"; echo "intervals: 1000"; echo "dt: 0.004";
  echo "solver { time_budget: 8 }"; } > "$work/long.pbtxt"
submit "$work/long.pbtxt" "$work/cancel.out" --cancel-after 0.4
check "cancelled job answered CANCELLED" "$work/cancel.out" "^reach_double: CANCELLED"
check "cancel logged" "$work/daemon.log" "cancel requested while running"

# 2. Concurrent clients each get their own plan.
clients=()
for t in reach_single base_goal reach_double; do submit "$work/tasks/$t.pbtxt" "$work/c_$t.out" & clients+=($!); done
wait "${clients[@]}"
for t in reach_single base_goal reach_double; do check "concurrent $t gets its own plan" "$work/c_$t.out" "^$t: OK"; done

# 3. SIGTERM while a job runs: the client gets an explicit status, the daemon exits 0.
submit "$work/tasks/reach_double.pbtxt" "$work/term.out" &
client_pid=$!
started=$(grep -c "started on worker" "$work/daemon.log")
for _ in $(seq 600); do  # until a worker has taken this job
  [ "$(grep -c "started on worker" "$work/daemon.log")" -gt "$started" ] && break
  sleep 0.1
done
kill -TERM "$daemon_pid"
wait "$daemon_pid"; rc=$?
wait "$client_pid"
echo "daemon exit $rc" > "$work/term_rc"
check "daemon exits 0 on SIGTERM" "$work/term_rc" "^daemon exit 0$"
check "running job answered SHUTTING_DOWN or OK" "$work/term.out" "^reach_double: (SHUTTING_DOWN|OK)"
check "shutdown logged" "$work/daemon.log" "stopped: [0-9]+ jobs done"
check "one log line per job" "$work/daemon.log" "job id=.* status=OK iterations=[0-9]+ solve_ms=[0-9.]+ queue_ms="

# 4. A queue limit below the offered load: BUSY, never silence. In order, not by racing four
# clients (whose start-up times decided whether the queue overflowed): a job that runs out its 8 s
# budget holds the one worker, a second waits in the queue of one, a third is answered BUSY.
sed -e 's/^queue_limit: .*/queue_limit: 1/' "$work/momentumd.pbtxt" > "$work/busy.pbtxt"
start_daemon "$work/busy.pbtxt" "$work/busy.log" --workers 1 --daemon-id e2e-busy
submit "$work/long.pbtxt" "$work/busy_1.out" & clients=($!)
for _ in $(seq 600); do grep -q "started on worker" "$work/busy.log" && break; sleep 0.1; done
submit "$work/tasks/reach_single.pbtxt" "$work/busy_2.out" & clients+=($!)
for _ in $(seq 600); do grep -q "^queued on e2e-busy" "$work/busy_2.out" && break; sleep 0.1; done
submit "$work/tasks/reach_single.pbtxt" "$work/busy_3.out"
wait "${clients[@]}"
check "overflow answered BUSY, the reason named" "$work/busy_3.out" "^reach_single: BUSY \(queue full \(1 jobs waiting\)\)"
check "the queued job still planned" "$work/busy_2.out" "^reach_single: OK"
check "the running one ran out its budget" "$work/busy_1.out" "^reach_double: TIMEOUT"
kill -TERM "$daemon_pid"; wait "$daemon_pid"

# 5. Two daemons share the load: each job planned by exactly one of them.
start_daemon "$work/momentumd.pbtxt" "$work/b.log" --workers 1 --daemon-id e2e-b; pid_b=$daemon_pid
start_daemon "$work/momentumd.pbtxt" "$work/c.log" --workers 1 --daemon-id e2e-c; pid_c=$daemon_pid
for _ in $(seq 100); do "$cli" status --domain "$domain" 2>/dev/null | grep -q e2e-b && "$cli" status --domain "$domain" | grep -q e2e-c && break; done
# Eight jobs: each client breaks a tie between equally loaded daemons at random (heartbeats come once
# a second); with four, all four went to one daemon in a CI run (a tie broken alike four times: 1 in 8).
clients=()
for i in 1 2 3 4 5 6 7 8; do submit "$work/tasks/base_goal.pbtxt" "$work/two_$i.out" & clients+=($!); sleep 0.3; done
wait "${clients[@]}"
cat "$work"/two_*.out > "$work/two_all"
check_count "two daemons: every job OK" "$work/two_all" "^base_goal: OK" 8
check "e2e-b planned some" "$work/b.log" "status=OK"
check "e2e-c planned some" "$work/c.log" "status=OK"
grep -ho "job id=[^ ]* client=[^ ]* status=OK" "$work/b.log" "$work/c.log" | sort | uniq -d > "$work/twice"
check "no job planned twice" <(wc -l < "$work/twice") "^0$"

# 6. kill -9 of the daemon running a job: the client moves the request to the other daemon.
submit "$work/tasks/reach_double.pbtxt" "$work/killed.out" &
client_pid=$!
victim=""
for _ in $(seq 600); do
  if [ "$(grep -c "started on worker" "$work/b.log")" -gt "$(grep -c "status=" "$work/b.log")" ]; then victim=$pid_b; survivor=$work/c.log; break; fi
  if [ "$(grep -c "started on worker" "$work/c.log")" -gt "$(grep -c "status=" "$work/c.log")" ]; then victim=$pid_c; survivor=$work/b.log; break; fi
  sleep 0.05
done
if [ -n "$victim" ]; then
  kill -KILL "$victim"; wait "$victim" 2>/dev/null
  wait "$client_pid"
  check "request of the killed daemon planned by the other" "$work/killed.out" "^reach_double: OK"
  check "the other daemon logged it" "$survivor" "status=OK iterations=[0-9]+ solve_ms=[0-9.]+ queue_ms=.*" 
else
  echo "FAIL no daemon started the job to be killed"; failures=$((failures + 1))
fi
for p in $pid_b $pid_c; do kill -TERM "$p" 2>/dev/null; done
wait

# 7. A rolling restart: a daemon stopped (SIGTERM) with one worker and five jobs (the long one
# running, the rest queued behind it) hands back what it has not finished, and the clients move those
# jobs to the daemon that took over (which gives the long one its 8 s budget).
start_daemon "$work/momentumd.pbtxt" "$work/d.log" --workers 1 --daemon-id e2e-d; pid_d=$daemon_pid
for _ in $(seq 100); do "$cli" status --domain "$domain" 2>/dev/null | grep -q e2e-d && break; done
clients=()
submit "$work/long.pbtxt" "$work/roll_1.out" & clients+=($!)
for _ in $(seq 600); do grep -q "^running on e2e-d" "$work/roll_1.out" 2>/dev/null && break; sleep 0.05; done
for i in 2 3 4 5; do submit "$work/tasks/reach_double.pbtxt" "$work/roll_$i.out" & clients+=($!); done
for _ in $(seq 600); do  # until e2e-d has acknowledged all five (each client prints "queued/running on e2e-d")
  [ "$(cat "$work"/roll_*.out 2>/dev/null | grep -cE "^(queued|running) on e2e-d")" -ge 5 ] && break
  sleep 0.05
done
start_daemon "$work/momentumd.pbtxt" "$work/e.log" --workers 1 --daemon-id e2e-e; pid_e=$daemon_pid
for _ in $(seq 100); do "$cli" status --domain "$domain" 2>/dev/null | grep -q e2e-e && break; done
kill -TERM "$pid_d"; wait "$pid_d"
wait "${clients[@]}"
cat "$work"/roll_*.out > "$work/roll_all"
check_count "rolling restart: every job planned" "$work/roll_all" "^reach_double: (OK|TIMEOUT)" 5
check "rolling restart: the stopped daemon handed jobs back" "$work/d.log" "status=SHUTTING_DOWN"
grep -c "status=OK" "$work/e.log" > "$work/e_ok"
check "rolling restart: the new daemon planned them" "$work/e_ok" "^[1-5]$"
kill -TERM "$pid_e"; wait "$pid_e"

# 8. A restart with no other daemon running (stop, then start): the handed-back jobs wait for the
# new daemon (the client's failover_wait, 10 s) instead of failing.
start_daemon "$work/momentumd.pbtxt" "$work/f.log" --workers 1 --daemon-id e2e-f; pid_f=$daemon_pid
for _ in $(seq 100); do "$cli" status --domain "$domain" 2>/dev/null | grep -q e2e-f && break; done
clients=()
for i in 1 2; do submit "$work/tasks/reach_single.pbtxt" "$work/restart_$i.out" & clients+=($!); done
for _ in $(seq 600); do
  [ "$(cat "$work"/restart_*.out 2>/dev/null | grep -cE "^(queued|running) on e2e-f")" -ge 2 ] && break
  sleep 0.05
done
kill -TERM "$pid_f"; wait "$pid_f"
start_daemon "$work/momentumd.pbtxt" "$work/g.log" --workers 1 --daemon-id e2e-g; pid_g=$daemon_pid
wait "${clients[@]}"
cat "$work"/restart_*.out > "$work/restart_all"
check_count "restart: the jobs wait for the new daemon" "$work/restart_all" "^reach_single: OK" 2 || cat "$work/f.log"
check "restart: the new daemon planned them" "$work/g.log" "status=OK"
kill -TERM "$pid_g"; wait "$pid_g"

if [ "$failures" -ne 0 ]; then echo "--- daemon logs"; cat "$work"/daemon.log "$work"/busy.log "$work"/b.log "$work"/c.log "$work"/d.log "$work"/e.log "$work"/g.log 2>/dev/null; fi
finish
