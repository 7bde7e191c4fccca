#!/usr/bin/env bash
# Plan results reach only their requester's DDS partition: a passive reader of
# rt/momentum/plan_result in the default partition, or in another client's, receives none of a
# client's plans, while the client gets them. A reader in every partition ("*") reads them, without
# DDS-Security (the control: the probe reads what it can; its permissions stop it under security).
# usage: results_private.sh MOMENTUMD MOMENTUM DDS_PROBE CONFIG_DIR DOMAIN
set -u
daemon_bin=$1 cli=$2 probe=$3 config=$4 domain=$5
profile=$config/fastdds/loopback.xml
source "$(dirname "$0")/../support/checks.sh"

start_daemon "$daemon_bin" "$config" "$profile" "$domain" private 1
transport_tasks "$config"
for who in default other every; do
  case $who in default) partition="" ;; other) partition="momentum_client_someone-else" ;; every) partition="*" ;; esac
  "$probe" eavesdrop "$domain" "$profile" 600 "$partition" > "$work/$who.out" 2>&1 &
  pids+=($!)
done
for _ in $(seq 300); do [ "$(cat "$work"/*.out | grep -c 'plan_result reader: created')" -ge 3 ] && break; sleep 0.1; done
sleep 2  # the probes' readers discovered
submit() { "$cli" submit "$work/tasks/$1.pbtxt" --domain "$domain" --profile "$profile" --timeout 600 >> "$work/client.out" 2>&1; }
submitted=0
for t in reach_single base_goal; do submit $t; submitted=$((submitted + 1)); done
sleep 2  # a result the probes would have received has arrived
# Each `momentum submit` is a new client with a partition of its own, so each result comes on a
# writer the probes have not seen before: the daemon waits for the client's reader to match, not
# for theirs, and on a loaded machine the "*" reader can match it after the write. The control
# needs one result read; a few more submissions give it the chance (and the checks more to leak).
while [ "$(grep -c '^plan result read' "$work/every.out")" -lt 1 ] && [ "$submitted" -lt 6 ]; do
  submit reach_single
  submitted=$((submitted + 1))
  sleep 2
done
check_count "the client gets every plan" "$work/client.out" ": OK" "$submitted"
check_count "a reader in the default partition reads none" "$work/default.out" "^plan result read" 0
check_count "a reader in another client's partition reads none" "$work/other.out" "^plan result read" 0
if grep -qE '^plan result read: task (reach_single|base_goal)$' "$work/every.out"; then
  echo "ok   control: a reader in every partition reads the client's plans (no DDS-Security here)"
else
  echo "FAIL control: a reader in every partition read none of $submitted plans:"
  cat "$work/every.out"
  failures=$((failures + 1))
fi
finish
