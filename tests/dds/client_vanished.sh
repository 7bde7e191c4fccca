#!/usr/bin/env bash
# A client killed with -9 (no cancel sent) leaves no orphaned job: when its request writer's DDS
# liveliness (1 s, the client library's default) lapses the daemon cancels its running job and
# drops its queued one, and the worker is free for the next client. The clients keep Fast DDS's
# default participant lease (20 s): the cancel comes from the liveliness, well before the lease
# would expire. The delay from the kill to the cancel is printed.
# usage: client_vanished.sh MOMENTUMD MOMENTUM CONFIG_DIR DOMAIN
set -u
daemon_bin=$1 cli=$2 config=$3 domain=$4
profile=$config/fastdds/loopback.xml
source "$(dirname "$0")/../support/checks.sh"

start_daemon "$daemon_bin" "$config" "$profile" "$domain" vanish 1
transport_tasks "$config"
client_profile=$profile
# A solve of tens of seconds (640 intervals, the daemon's budget of 600 s) on the one worker, and a job
# queued behind it from another client.
# The long job without the tasks' jerk cost, which makes it converge in fewer iterations:
# as long as these checks were sized for.
{ grep -v "^intervals:\|^dt:\|^joint_jerk_weight:" "$config/tasks/reach_single.pbtxt"; echo "intervals: 640"; echo "dt: 0.00625"; } \
  > "$work/long.pbtxt"
"$cli" submit "$work/long.pbtxt" --domain "$domain" --profile "$client_profile" --timeout 600 > /dev/null 2> "$work/a.err" &
a=$!
pids+=($a)
for _ in $(seq 600); do grep -q "^running" "$work/a.err" && break; sleep 0.1; done
"$cli" submit "$work/tasks/base_goal.pbtxt" --domain "$domain" --profile "$client_profile" --timeout 600 \
  > /dev/null 2> "$work/b.err" &
b=$!
pids+=($b)
for _ in $(seq 600); do grep -q "^queued" "$work/b.err" && break; sleep 0.1; done
check "A runs" "$work/a.err" "^running on vanish"
check "B waits behind it" "$work/b.err" "^queued on vanish"

wait_for() {  # wait_for REGEX: up to 120 s for a daemon log line
  for _ in $(seq 1200); do grep -qE -- "$1" "$work/daemon.log" && return; sleep 0.1; done
}
kill -KILL $b
wait $b 2>/dev/null
wait_for "its requester is gone"
check "the queued job of the killed client is dropped" "$work/daemon.log" "status=CANCELLED while queued: its requester is gone"
check "by its writer's liveliness, not the 20 s lease" "$work/daemon.log" "requester [0-9a-f.]+ lost its liveliness: it is gone"
killed=$(date +%s.%N)
kill -KILL $a
wait $a 2>/dev/null
wait_for "requester gone: cancelling"
seen=$(date +%s.%N)
check "the running job of the killed client is cancelled" "$work/daemon.log" "requester gone: cancelling its 1 running job"
wait_for "status=CANCELLED iterations"
check "its worker stops" "$work/daemon.log" "status=CANCELLED iterations"
echo "kill -9 to cancel: $(awk -v a="$killed" -v b="$seen" 'BEGIN { printf "%.1f", b - a }') s (liveliness 1 s, lease 20 s; polled every 0.1 s)"
"$cli" submit "$work/tasks/base_goal.pbtxt" --domain "$domain" --profile "$profile" --timeout 600 > "$work/c.out" 2>&1
check "the worker is free for the next client" "$work/c.out" "^base_goal: OK"
finish
