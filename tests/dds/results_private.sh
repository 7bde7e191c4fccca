#!/usr/bin/env bash
# Plan results reach only their requester's DDS partition: a passive reader of
# rt/momentum/plan_result in the default partition, or in another client's, receives none of a
# client's plans, while the client gets them. A reader in every partition ("*") does, without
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
for t in reach_single base_goal; do
  "$cli" submit "$work/tasks/$t.pbtxt" --domain "$domain" --profile "$profile" --timeout 600 >> "$work/client.out" 2>&1
done
check_count "the client gets both plans" "$work/client.out" ": OK" 2
sleep 2  # a result the probes would have received has arrived
check_count "a reader in the default partition reads none" "$work/default.out" "^plan result read" 0
check_count "a reader in another client's partition reads none" "$work/other.out" "^plan result read" 0
check_count "control: a reader in every partition reads both (no DDS-Security here)" "$work/every.out" \
  "^plan result read: task (reach_single|base_goal)$" 2
finish
