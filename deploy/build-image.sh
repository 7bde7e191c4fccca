#!/usr/bin/env bash
# Builds localhost/momentum:latest with podman, without any registry: the base image is
# debootstrapped from the apt mirror this machine uses (cached in $MOMENTUM_IMAGE_CACHE).
# usage: deploy/build-image.sh [PODMAN_ROOT]   (a podman storage root; default podman's own)
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
cache="${MOMENTUM_IMAGE_CACHE:-/var/cache/momentum-image}"
podman=(podman --runtime runc)
if [ $# -ge 1 ]; then podman+=(--root "$1/storage" --runroot "$1/run"); fi
for tool in podman debootstrap runc; do
  command -v "$tool" > /dev/null || { echo "build-image: $tool is missing (apt-get install podman debootstrap runc)" >&2; exit 2; }
done
# The mirror apt uses (its URIs: or deb lines, not comments).
mirror="$(grep -rhE '^(URIs:|deb )' /etc/apt/sources.list /etc/apt/sources.list.d/ 2>/dev/null |
  grep -oE 'https?://[^ ]+/debian/?( |$)' | head -1 | tr -d ' ' || true)"
mirror="${mirror:-http://deb.debian.org/debian}"
if ! "${podman[@]}" image exists localhost/bookworm-base; then
  if [ ! -f "$cache/bookworm-base.tar" ]; then
    mkdir -p "$cache"
    rootfs="$(mktemp -d)"
    debootstrap --variant=minbase bookworm "$rootfs" "$mirror" > "$cache/debootstrap.log" 2>&1
    rm -rf "$rootfs"/var/cache/apt/archives/*.deb
    tar -C "$rootfs" -cf "$cache/bookworm-base.tar" .
    rm -rf "$rootfs"
  fi
  "${podman[@]}" import "$cache/bookworm-base.tar" localhost/bookworm-base > /dev/null
fi
ca=()
if [ -f /etc/ssl/certs/ca-certificates.crt ]; then ca=(--volume /etc/ssl/certs/ca-certificates.crt:/run/host-ca.crt:ro); fi
revision="$(git -C "$root" rev-parse --short=12 HEAD 2>/dev/null || echo unknown)"
"${podman[@]}" build --isolation=chroot --pull=never --build-arg BASE=localhost/bookworm-base \
  --build-arg MOMENTUM_GIT_REVISION="$revision" "${ca[@]}" \
  -f "$root/deploy/Dockerfile" -t localhost/momentum:latest "$root"
