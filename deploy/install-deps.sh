#!/usr/bin/env bash
# Installs every Debian 12 package that Momentum's build, tests and tools need.
# Idempotent: when everything is present it only runs dpkg-query and exits.
set -euo pipefail

PACKAGES=(
  build-essential cmake ninja-build pkg-config git ccache
  libeigen3-dev
  coinor-libipopt-dev liblapack-dev libblas-dev libsuitesparse-dev
  liburdfdom-dev liburdfdom-tools
  libprotobuf-dev protobuf-compiler
  libspdlog-dev libfmt-dev libcli11-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libdart-dev libdart-utils-urdf-dev
  libopenblas0-pthread
  libfastrtps-dev libfastcdr-dev libtinyxml2-dev fastddsgen fastdds-tools
  rosidl-tools python3-rosidl python3-catkin-pkg python3-empy python3-yaml openssl tcpdump iproute2
  cyclonedds-dev cyclonedds-tools
  chromium chromium-driver
  clang-format clang libclang-rt-dev
  podman runc debootstrap catatonit
)

# The report's browser code needs Node.js and npm; a machine may have its own (not from Debian).
if ! command -v npm > /dev/null 2>&1; then PACKAGES+=(nodejs npm); fi

missing=()
for p in "${PACKAGES[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi

echo "install-deps: installing ${missing[*]}" >&2
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
