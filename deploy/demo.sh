#!/usr/bin/env bash
# The main job on the built-in default: the CMU ballbot model and the paper's experiments.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
"$root/deploy/build.sh" "$root/build" >/dev/null
exec "$root/build/client/momentum" demo "$@"
