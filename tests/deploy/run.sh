#!/usr/bin/env bash
# One command: builds the image here without a registry, runs momentumd in a container and, from
# the host, submits a paper experiment and receives the plan; then the compose set-up (daemon and
# controller containers, host networking) plans and executes an experiment end to end; then the
# Kubernetes manifests under `podman kube play` (Discovery Server, two daemons, a client plan).
# usage: tests/deploy/run.sh HOST_MOMENTUM_CLI DDS_PROBE   (needs podman, debootstrap, runc)
set -u
cli=$1 probe=$2
root="$(cd "$(dirname "$0")/../.." && pwd)"
work="$(mktemp -d)"
store="$work/podman"
podman=(podman --runtime runc --root "$store/storage" --runroot "$store/run")
limits=(--ulimit nofile=20000:20000 --ulimit nproc=32768:32768)
domain=77
# The host's participants run as root, the containers' as the image's user: shared-memory segments
# one creates (mode 0644) the other cannot write, so the host side uses UDP on loopback only.
profile="$root/config/fastdds/loopback.xml"
failures=0
cleanup() {
  "${podman[@]}" rm -f -t 2 momentum-e2e-daemon momentum-e2e-controller > /dev/null 2>&1
  "${podman[@]}" system reset -f > /dev/null 2>&1
  rm -rf "$work"
}
trap cleanup EXIT
check() { if grep -qE "$3" "$2"; then echo "ok   $1"; else echo "FAIL $1: expected /$3/ in:"; cat "$2"; failures=$((failures + 1)); fi; }

start=$(date +%s)
revision=$(git -C "$root" rev-parse --short=12 HEAD)  # what build-image.sh passes, before it starts
"$root/deploy/build-image.sh" "$store" > "$work/build.log" 2>&1 || { tail -30 "$work/build.log"; exit 1; }
echo "image built in $(( $(date +%s) - start )) s: $("${podman[@]}" image inspect localhost/momentum:latest --format '{{.Size}}') bytes"

"${podman[@]}" run -d --name momentum-e2e-daemon --network=host --ipc=host "${limits[@]}" \
  -e MOMENTUM_DOMAIN=$domain localhost/momentum:latest > /dev/null
"$cli" status --domain $domain --profile "$profile" > "$work/status" 2>&1
check "the daemon in its container answers status" "$work/status" "workers 0/[0-9]+ busy"
"$cli" submit "$root/config/tasks/reach_double.pbtxt" --domain $domain --profile "$profile" --timeout 300 > "$work/plan" 2>&1
check "a host client gets its plan from the container" "$work/plan" "^reach_double: OK"
"${podman[@]}" exec momentum-e2e-daemon momentum status --domain $domain --timeout 5 > "$work/health" 2>&1
check "the health check's command succeeds inside" "$work/health" " workers "
# The image holds the install tree: the binaries on PATH from /opt/momentum/bin, their data beside
# them (the daemon above started with no --config), and the revision the image was built from.
"${podman[@]}" exec momentum-e2e-daemon sh -c 'command -v momentumd; momentum --version; ls /opt/momentum/share/momentum' \
  > "$work/tree" 2>&1
check "the image's binaries are the installed ones" "$work/tree" "^/opt/momentum/bin/momentumd$"
check "the image's --version names this revision" "$work/tree" "^momentum [0-9.]+ \(git $revision\)$"
check "the image's data is the installed share/momentum" "$work/tree" "^config$"

# The compose set-up: the controller joins (same image, its own entrypoint).
"${podman[@]}" run -d --name momentum-e2e-controller --network=host --ipc=host "${limits[@]}" \
  --entrypoint momentum-controller localhost/momentum:latest serve --domain $domain --realtime-factor 4 > /dev/null
"$probe" summaries $domain "$profile" 1 300 > "$work/summary" 2>&1 &
probe_pid=$!
sleep 3
"$cli" submit "$root/config/tasks/base_goal.pbtxt" --domain $domain --profile "$profile" --timeout 300 > "$work/plan2" 2>&1
check "compose: planned" "$work/plan2" "^base_goal: OK"
wait $probe_pid
check "compose: executed by the controller container" "$work/summary" "^tracking_summary: balanced"
"${podman[@]}" stop -t 10 momentum-e2e-daemon > /dev/null
"${podman[@]}" logs momentum-e2e-daemon > "$work/daemon.log" 2>&1
check "the daemon container stopped in order" "$work/daemon.log" "stopped: [0-9]+ jobs done"

# The Kubernetes manifests under podman kube play, on the image built above.
"$root/tests/deploy/kube_play.sh" "$cli" "$store" || failures=$((failures + 1))

echo "$failures failure(s)"
[ "$failures" -eq 0 ]
