#!/usr/bin/env bash
# A fleet without multicast: a local Fast DDS Discovery Server, two daemons and a client that find
# each other only through it; the jobs are shared between the daemons.
# usage: discovery_server.sh MOMENTUMD MOMENTUM CONFIG_DIR DOMAIN PORT
set -u
daemon_bin=$1 cli=$2 config=$3 domain=$4 port=$5
source "$(dirname "$0")/../support/checks.sh"
transport_tasks "$config"
# The server binary itself: `fastdds discovery` is a Python wrapper whose child outlives a kill.
command -v fast-discovery-server > /dev/null || { echo "fast-discovery-server (Debian fastdds-tools) is missing"; exit 1; }

sed "s#<port>11811</port>#<port>$port</port>#" "$config/fastdds/discovery_client.xml" > "$work/client.xml"
fast-discovery-server -i 0 -l 127.0.0.1 -p "$port" > "$work/server.log" 2>&1 &
pids+=($!)
daemon_config "$config" "$work/client.xml" "$work/momentumd.pbtxt"
for id in fleet-a fleet-b; do
  "$daemon_bin" --config "$work/momentumd.pbtxt" --domain "$domain" --workers 1 --daemon-id $id > "$work/$id.log" 2>&1 &
  pids+=($!)
done
for _ in $(seq 50); do
  "$cli" status --domain "$domain" --profile "$work/client.xml" > "$work/status" 2>&1
  grep -q fleet-a "$work/status" && grep -q fleet-b "$work/status" && break
done
check "the client sees both daemons through the server" "$work/status" "fleet-b"
clients=()
for i in 1 2 3 4 5 6; do
  "$cli" submit "$work/tasks/base_goal.pbtxt" --domain "$domain" --profile "$work/client.xml" --timeout 600 > "$work/job_$i" 2>&1 &
  clients+=($!)
  sleep 0.3
done
wait "${clients[@]}"
cat "$work"/job_* > "$work/jobs"
check_count "every job planned" "$work/jobs" "^base_goal: OK" 6
check "fleet-a planned some" "$work/fleet-a.log" "status=OK"
check "fleet-b planned some" "$work/fleet-b.log" "status=OK"
finish
