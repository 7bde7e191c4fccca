#!/usr/bin/env bash
# The main job on the built-in default: starts momentumd on the CMU ballbot model and its shipped
# config, submits the paper's three experiments through the client library, prints their results
# (plans in out/), and stops the daemon. MOMENTUM_DOMAIN picks the DDS domain (default 0).
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
"$root/deploy/build.sh" "$root/build" >/dev/null
domain="${MOMENTUM_DOMAIN:-0}"
log="$(mktemp)"
"$root/build/server/momentumd" --domain "$domain" > "$log" 2>&1 &
daemon=$!
stop() { kill -TERM "$daemon" 2>/dev/null && wait "$daemon" || true; }
trap stop EXIT
rc=0
"$root/build/client/momentum" demo --daemon --domain "$domain" "$@" || rc=$?
stop
trap - EXIT
echo "--- momentumd log"
cat "$log"
rm -f "$log"
exit "$rc"
