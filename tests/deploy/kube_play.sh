#!/usr/bin/env bash
# The Kubernetes manifests (deploy/kubernetes/) under `podman kube play`, on an image built by
# deploy/build-image.sh into the podman store STORE: the Discovery Server, two daemons and a
# client on the host that finds them only through the server and gets its plan.
# usage: tests/deploy/kube_play.sh HOST_MOMENTUM_CLI STORE
set -u
cli=$1 store=$2
root="$(cd "$(dirname "$0")/../.." && pwd)"
podman=(podman --runtime runc --root "$store/storage" --runroot "$store/run")
kube=$(mktemp -d)
failures=0
cleanup() {
  "${podman[@]}" pod rm -f -a -t 2 > /dev/null 2>&1
  rm -rf "$kube"
}
trap cleanup EXIT
check() { if grep -qE "$3" "$2"; then echo "ok   $1"; else echo "FAIL $1: expected /$3/ in:"; cat "$2"; failures=$((failures + 1)); fi; }

# The manifests as shipped, but for two changes that one host needs: the Discovery Server's
# cluster address becomes the loopback (the pods use the host's network; podman has no Service
# addresses), and its containerPort goes (podman maps no ports on the host network). podman makes
# one pod of a Deployment whatever its replicas, so the daemons' Deployment is played twice, the
# second under another name.
printf '[containers]\ndefault_ulimits = ["nofile=20000:20000", "nproc=32768:32768"]\n' > "$kube/containers.conf"
sed 's/10\.96\.118\.11/127.0.0.1/' "$root/deploy/kubernetes/momentumd.yaml" > "$kube/momentumd.yaml"
# Host networking takes no port mappings (podman refuses containerPort there): the server's goes.
sed '/^          ports:$/,+1d' "$root/deploy/kubernetes/discovery-server.yaml" > "$kube/discovery-server.yaml"
sed -e 's/name: momentumd$/name: momentumd-b/' -e 's/name: momentumd-config$/name: momentumd-b-config/' \
  "$kube/momentumd.yaml" > "$kube/momentumd-b.yaml"
kube_play() { CONTAINERS_CONF=$kube/containers.conf "${podman[@]}" kube play --network host "$@"; }
kube_play "$kube/discovery-server.yaml" > "$kube/play.log" 2>&1 &&
  kube_play "$kube/momentumd.yaml" >> "$kube/play.log" 2>&1 &&
  kube_play "$kube/momentumd-b.yaml" >> "$kube/play.log" 2>&1
check "kube play: the discovery server and two daemon pods start" "$kube/play.log" "^Pod:" || exit 1
"${podman[@]}" pod ps > "$kube/pods" 2>&1
# The host's client: the shipped discovery-client profile (this host's server) on UDP only, as the
# pods' (shared memory between root on the host and the image's user is not writable).
sed -e 's#<participant profile_name#<transport_descriptors><transport_descriptor><transport_id>udp</transport_id><type>UDPv4</type></transport_descriptor></transport_descriptors>\n    <participant profile_name#' \
    -e 's#<rtps>#<rtps><userTransports><transport_id>udp</transport_id></userTransports><useBuiltinTransports>false</useBuiltinTransports>#' \
    "$root/config/fastdds/discovery_client.xml" > "$kube/client.xml"
for _ in $(seq 30); do
  "$cli" status --domain 0 --profile "$kube/client.xml" --timeout 5 > "$kube/status" 2>&1
  [ "$(grep -c ' workers ' "$kube/status")" -ge 2 ] && break
  sleep 2
done
check_daemons() { [ "$(grep -c ' workers ' "$kube/status")" -ge 2 ] && echo "ok   $1" || { echo "FAIL $1:"; cat "$kube/status" "$kube/pods"; failures=$((failures + 1)); }; }
check_daemons "kube play: the client sees both daemons through the discovery server"
"$cli" submit "$root/config/tasks/reach_single.pbtxt" --domain 0 --profile "$kube/client.xml" --timeout 300 > "$kube/plan" 2>&1
check "kube play: a client plan" "$kube/plan" "^reach_single: OK"
for pod in $("${podman[@]}" pod ps --format '{{.Name}}'); do "${podman[@]}" pod logs "$pod" >> "$kube/pods.log" 2>&1; done
# Every container's daemon is PID 1: the default id must still differ (the host name's part).
grep -oE "momentumd momentumd-[^ ]+ ready" "$kube/pods.log" | sort -u > "$kube/ids"
check "kube play: the two daemons have distinct default ids" <(wc -l < "$kube/ids") "^2$" || cat "$kube/pods.log"
check_not() { if grep -qE "$3" "$2"; then echo "FAIL $1:"; cat "$2"; failures=$((failures + 1)); else echo "ok   $1"; fi; }
check_not "kube play: no daemon stopped as a duplicate" "$kube/pods.log" "is already used by another momentumd"

echo "kube play: $failures failure(s)"
[ "$failures" -eq 0 ]
