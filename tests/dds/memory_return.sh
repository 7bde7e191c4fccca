#!/usr/bin/env bash
# Memory comes back after a big job: one job of 1,000 intervals (the most a task may have) took a
# daemon's RSS from 72 to 650 MB, and it stayed at 391 MB after the jobs that followed (the KKT
# analysis cache, Ipopt's factors and glibc's free lists held it). RSS after the big job and one
# normal job must be within 20 % of its warm value (after three normal jobs).
# Release builds only: the sanitizers' allocators keep freed memory in quarantine by design.
# usage: memory_return.sh MOMENTUMD MOMENTUM CONFIG_DIR DOMAIN
set -u
daemon_bin=$1 cli=$2 config=$3 domain=$4
profile=$config/fastdds/loopback.xml
source "$(dirname "$0")/../support/checks.sh"

start_daemon "$daemon_bin" "$config" "$profile" "$domain" memory 1
daemon_pid=${pids[-1]}
rss_kb() { awk '/^VmRSS/ { print $2 }' "/proc/$daemon_pid/status"; }
submit() { "$cli" submit "$1" --domain "$domain" --profile "$profile" --timeout 600 >> "$work/submits.out" 2>&1; }
# The long job without the tasks' jerk cost, which makes it converge in fewer iterations:
# as long as these checks were sized for.
{ grep -v "^intervals:\|^dt:\|^joint_jerk_weight:" "$config/tasks/reach_single.pbtxt"; echo "intervals: 1000"; echo "dt: 0.004";
  echo "solver { time_budget: 6 }"; } > "$work/big.pbtxt"

for _ in 1 2 3; do submit "$config/tasks/base_goal.pbtxt"; done
warm=$(rss_kb)
submit "$work/big.pbtxt"
submit "$config/tasks/base_goal.pbtxt"
after=$(rss_kb)
echo "RSS warm $warm kB, after the big job and one more $after kB"
check_count "every job was answered" "$work/submits.out" "^(base_goal|reach_single): (OK|TIMEOUT)" 5
check "the big job ran (OK or out of budget)" "$work/submits.out" "^reach_single: (OK|TIMEOUT)"
if [ "$after" -le $((warm * 12 / 10)) ]; then
  echo "ok   RSS back within 20 % of its warm value"
else
  echo "FAIL RSS $after kB, more than 1.2 x its warm $warm kB"
  failures=$((failures + 1))
fi
finish
