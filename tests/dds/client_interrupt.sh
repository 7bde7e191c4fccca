#!/usr/bin/env bash
# A client stopped with Ctrl-C (SIGINT) or SIGTERM while its job runs cancels the job: the daemon
# answers CANCELLED and frees the worker at once, instead of solving on for the job's whole budget.
# usage: client_interrupt.sh MOMENTUMD MOMENTUM CONFIG_DIR DOMAIN
set -u
daemon_bin=$1 cli=$2 config=$3 domain=$4
profile=$config/fastdds/loopback.xml
source "$(dirname "$0")/../support/checks.sh"

start_daemon "$daemon_bin" "$config" "$profile" "$domain" interrupt 1
# A solve that runs for many seconds (160 intervals), so that the signal comes while it runs.
# The long job without the tasks' jerk cost, which makes it converge in fewer iterations:
# as long as these checks were sized for.
{ grep -v "^intervals:\|^dt:\|^joint_jerk_weight:" "$config/tasks/reach_single.pbtxt"; echo "intervals: 160"; echo "dt: 0.025"; } \
  > "$work/long.pbtxt"

for signal in INT TERM; do
  "$cli" submit "$work/long.pbtxt" --domain "$domain" --profile "$profile" --timeout 600 \
    > "$work/$signal.out" 2> "$work/$signal.err" &
  client=$!
  pids+=($client)
  for _ in $(seq 6000); do
    grep -q "^running" "$work/$signal.err" && break
    kill -0 $client 2>/dev/null || break  # it ended (no daemon?): the checks below say so
    sleep 0.1
  done
  check "SIG$signal: the job runs" "$work/$signal.err" "^running on interrupt"
  kill -$signal $client
  wait $client
  echo "exit $?" >> "$work/$signal.out"
  check "SIG$signal: the client reports the job cancelled" "$work/$signal.out" "^reach_single: CANCELLED"
  check "SIG$signal: exit 3 (plan not OK)" "$work/$signal.out" "^exit 3$"
done
check_count "the daemon cancelled both jobs" "$work/daemon.log" "status=CANCELLED" 2
# The worker is free again: a small job is planned at once.
{ grep -v "^intervals:" "$config/tasks/base_goal.pbtxt"; echo "intervals: 10"; } > "$work/small.pbtxt"
"$cli" submit "$work/small.pbtxt" --domain "$domain" --profile "$profile" --timeout 600 > "$work/small.out" 2>&1
check "the worker is free for the next job" "$work/small.out" "^base_goal: (OK|TIMEOUT)"
finish
