#!/usr/bin/env bash
# A small version of the load acceptance: K clients x M jobs against one daemon with 2 workers —
# nothing lost, every reply for its own request, no BUSY while the queue limit is above the offered
# load; with the limit below it, BUSY replies and still nothing lost. The actuator limits are off: the
# test is of the transport and the job logic, and they make the solves 2-3x dearer under ASan.
# usage: load_small.sh MOMENTUMD MOMENTUM CONFIG_DIR DOMAIN
set -u
daemon_bin=$1 cli=$2 config=$3 domain=$4
# shared memory, as shipped (the clients of one load process share the host with the daemon).
profile=$config/fastdds/shm.xml
source "$(dirname "$0")/../support/checks.sh"
daemon_config "$config" "$profile" "$work/momentumd.pbtxt"

"$daemon_bin" --config "$work/momentumd.pbtxt" --domain "$domain" --workers 2 > "$work/daemon.log" 2>&1 &
pid=$!; pids+=($pid)
"$cli" load --clients 4 --jobs 4 --domain "$domain" --profile "$profile" --timeout 600 --ignore-limits --allow-collision > "$work/load" 2>&1
cat "$work/load"
check "nothing lost" "$work/load" "^lost: 0$"
check "every reply for its own request" "$work/load" "^mismatched: 0$"
check "all 16 planned, no BUSY below the queue limit" "$work/load" "^statuses: OK=16$"
kill -TERM $pid; wait $pid

sed -e 's/^queue_limit: .*/queue_limit: 1/' "$work/momentumd.pbtxt" > "$work/busy.pbtxt"
"$daemon_bin" --config "$work/busy.pbtxt" --domain "$domain" --workers 1 > "$work/busy.log" 2>&1 &
pid=$!; pids+=($pid)
"$cli" load --clients 4 --jobs 2 --domain "$domain" --profile "$profile" --timeout 600 --ignore-limits --allow-collision > "$work/busy" 2>&1
cat "$work/busy"
check "over the limit: BUSY replies" "$work/busy" "^statuses:.* BUSY=[1-9]"
check "over the limit: still nothing lost" "$work/busy" "^lost: 0$"
kill -TERM $pid; wait $pid
finish
