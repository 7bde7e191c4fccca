#!/usr/bin/env bash
# Runs the whole test suite: a Release build and an ASan/UBSan build of the tests.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
jobs="$(nproc)"
# Each phase's wall time, for keeping the CI run within its budget.
phase_start=$SECONDS
phase_done() { echo "== $1 took $((SECONDS - phase_start)) s"; phase_start=$SECONDS; }

echo "== Release build and tests"
"$root/deploy/build.sh" "$root/build" -DCMAKE_BUILD_TYPE=Release
phase_done "Release build"
ctest --test-dir "$root/build" --output-on-failure --parallel "$jobs" --timeout 900
phase_done "Release tests"

if command -v podman > /dev/null 2>&1; then
  # The image, the compose set-up and the Kubernetes manifests under podman kube play (about 9 min).
  echo "== Container image, compose and kube play"
  "$root/tests/deploy/run.sh" "$root/build/client/momentum" "$root/build/tests/dds_probe"
  phase_done "containers"
fi

echo "== ASan/UBSan build and tests"
"$root/deploy/build.sh" "$root/build-sanitize" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DMOMENTUM_SANITIZE=ON \
  -DMOMENTUM_BUILD_BENCHMARKS=OFF
phase_done "ASan/UBSan build"
# new_delete_type_mismatch: Debian's libfastrtps 2.9.1 trips it in its own RTPSReader destructor.
# tests/lsan.supp: leaks in third-party libraries only (see the file).
ASAN_OPTIONS=detect_leaks=1:new_delete_type_mismatch=0 UBSAN_OPTIONS=print_stacktrace=1 \
  LSAN_OPTIONS="suppressions=$root/tests/lsan.supp" \
  ctest --test-dir "$root/build-sanitize" --output-on-failure --parallel "$jobs" --timeout 1800
phase_done "ASan/UBSan tests"

if command -v clang++ > /dev/null 2>&1; then
  echo "== libFuzzer targets, 30 s each"
  "$root/deploy/fuzz.sh" 30
  phase_done "fuzzers"
fi
