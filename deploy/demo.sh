#!/usr/bin/env bash
# The main job on the built-in default, the whole system: momentumd (the planner) and
# momentum-controller (the 500 Hz controller with the DART-simulated CMU ballbot) start on their
# shipped configs; the paper's three experiments are planned through the client library and each
# is executed on the simulated robot, printing the plan's figures and the tracking figures; the plans
# and their HTML reports (plots and a 3D replay with the executed motion) go to out/. MOMENTUM_DOMAIN picks the DDS domain (default 0); MOMENTUM_REALTIME the simulation's speed
# (default 1: real time).
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
"$root/deploy/build.sh" "$root/build" >/dev/null
domain="${MOMENTUM_DOMAIN:-0}"
logs="$(mktemp -d)"
"$root/build/server/momentumd" --domain "$domain" > "$logs/momentumd.log" 2>&1 &
daemon=$!
"$root/build/controller/momentum-controller" serve --domain "$domain" --reset-each-plan \
  --realtime-factor "${MOMENTUM_REALTIME:-1}" > "$logs/controller.log" 2>&1 &
controller=$!
stop() {
  kill -TERM "$controller" "$daemon" 2>/dev/null || true
  wait "$controller" "$daemon" 2>/dev/null || true
}
trap stop EXIT
for _ in $(seq 100); do grep -q ready "$logs/controller.log" && break; sleep 0.1; done
rc=0
"$root/build/client/momentum" demo --execute --domain "$domain" "$@" || rc=$?
stop
trap - EXIT
# The reports: each plan with its execution replayed on the simulator (offline, faster than real time).
for name in reach_single reach_double base_goal; do
  [ -f "out/$name.json" ] || continue
  "$root/build/controller/momentum-controller" run "out/$name.json" --log "out/${name}_tracking.json" > /dev/null 2>&1 || rc=3
  "$root/build/client/momentum" report "out/$name.json" --tracking "out/${name}_tracking.json" -o "out/$name.html" || rc=3
done
echo "--- momentumd log"
cat "$logs/momentumd.log"
echo "--- momentum-controller log"
grep -v "Warning \[BodyNode" "$logs/controller.log" || true
rm -rf "$logs"
exit "$rc"
