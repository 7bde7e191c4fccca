#!/usr/bin/env bash
# Only the requester cancels its job. Job keys can be read on the progress topic; a participant
# that cancels every job it sees there (dds_probe cancel_all) must leave a running job and a
# queued one to run. The requester's own cancel still works.
# usage: foreign_cancel.sh MOMENTUMD MOMENTUM DDS_PROBE CONFIG_DIR DOMAIN
set -u
daemon_bin=$1 cli=$2 probe=$3 config=$4 domain=$5
profile=$config/fastdds/loopback.xml
source "$(dirname "$0")/../support/checks.sh"

start_daemon "$daemon_bin" "$config" "$profile" "$domain" owner 1
transport_tasks "$config"
"$probe" cancel_all "$domain" "$profile" 600 > "$work/probe.out" 2>&1 &
probe_pid=$!
pids+=($probe_pid)
# A: runs for its whole CPU budget (1,000 intervals, the most a task may have, do not converge in
# 8 s, in Release or under the sanitizers; 320 intervals did until 2026-12-18, in 7.5 s); B: waits
# behind it in the queue of the one worker.
# The long job without the tasks' jerk cost, which makes it converge in fewer iterations:
# as long as these checks were sized for.
{ grep -v "^intervals:\|^dt:\|^joint_jerk_weight:" "$config/tasks/reach_single.pbtxt"; echo "intervals: 1000"; echo "dt: 0.004";
  echo "solver { time_budget: 8 }"; } > "$work/long.pbtxt"
"$cli" submit "$work/long.pbtxt" --domain "$domain" --profile "$profile" --timeout 600 \
  > "$work/a.out" 2> "$work/a.err" &
a=$!
pids+=($a)
for _ in $(seq 600); do grep -q "started on worker" "$work/daemon.log" && break; sleep 0.1; done
"$cli" submit "$work/tasks/base_goal.pbtxt" --domain "$domain" --profile "$profile" --timeout 600 \
  > "$work/b.out" 2> "$work/b.err" &
b=$!
pids+=($b)
wait $a
wait $b
check "B waited in the queue" "$work/b.err" "^queued on owner"
check_count "the probe sent a cancel for both jobs" "$work/probe.out" "^cancel sent" 2
check "A ran its whole budget (TIMEOUT), not CANCELLED" "$work/a.out" "^reach_single: TIMEOUT"
check "B was planned" "$work/b.out" "^base_goal: OK"
check_count "the daemon refused both foreign cancels" "$work/daemon.log" \
  "cancel refused: sent by another participant" 2
check_not "no job was cancelled" "$work/daemon.log" "status=CANCELLED"

# The requester's own cancel still works.
"$cli" submit "$work/long.pbtxt" --domain "$domain" --profile "$profile" --timeout 600 --cancel-after 1 \
  > "$work/c.out" 2>&1
check "the requester cancels its own job" "$work/c.out" "^reach_single: CANCELLED"
finish
