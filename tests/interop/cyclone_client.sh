#!/usr/bin/env bash
# momentumd (Fast DDS) serves a client written with Cyclone DDS: PlanResult and JointTrajectory.
# Both on their implementations' default transports (the configuration verified in
# shared/notes/fastdds.md), on a domain of their own.
# usage: cyclone_client.sh MOMENTUMD CYCLONE_CLIENT CONFIG_DIR DOMAIN
set -u
daemon_bin=$1 client=$2 config=$3 domain=$4
work=$(mktemp -d)
sed -e "s#^model: .*#model: \"$config/ballbot/model.pbtxt\"#" -e 's#^fastdds_profile: .*#fastdds_profile: ""#' \
    -e "s#^default_time_budget: .*#default_time_budget: 600#" -e "s#^max_time_budget: .*#max_time_budget: 3600#" "$config/momentumd.pbtxt" > "$work/momentumd.pbtxt"
"$daemon_bin" --config "$work/momentumd.pbtxt" --domain "$domain" --daemon-id interop > "$work/daemon.log" 2>&1 &
daemon=$!
trap 'kill -KILL $daemon 2>/dev/null; rm -rf "$work"' EXIT
"$client" "$domain" 300 > "$work/client.out" 2>&1
rc=$?
cat "$work/client.out"
failures=0
grep -qE "^cyclone PlanResult: request cyclone-1 from interop, status 1 \(Solve_Succeeded\), 41 knots, 19 joints, error 0\.00[0-2]" "$work/client.out" || { echo "FAIL PlanResult"; failures=1; }
grep -qE "^cyclone JointTrajectory: 19 joints, 41 points, frame world, last at 4 s" "$work/client.out" || { echo "FAIL JointTrajectory"; failures=1; }
kill -TERM $daemon; wait $daemon
if [ $failures -ne 0 ] || [ $rc -ne 0 ]; then cat "$work/daemon.log"; exit 1; fi
echo "ok   Cyclone DDS client served by momentumd"
