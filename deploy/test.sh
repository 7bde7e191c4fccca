#!/usr/bin/env bash
# Runs the whole test suite: a Release build and an ASan/UBSan build of the tests.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
jobs="$(nproc)"

echo "== Release build and tests"
"$root/deploy/build.sh" "$root/build" -DCMAKE_BUILD_TYPE=Release
ctest --test-dir "$root/build" --output-on-failure --parallel "$jobs" --timeout 900

echo "== ASan/UBSan build and tests"
"$root/deploy/build.sh" "$root/build-sanitize" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DMOMENTUM_SANITIZE=ON \
  -DMOMENTUM_BUILD_BENCHMARKS=OFF
# new_delete_type_mismatch: Debian's libfastrtps 2.9.1 trips it in its own RTPSReader destructor.
# tests/lsan.supp: leaks in third-party libraries only (see the file).
ASAN_OPTIONS=detect_leaks=1:new_delete_type_mismatch=0 UBSAN_OPTIONS=print_stacktrace=1 \
  LSAN_OPTIONS="suppressions=$root/tests/lsan.supp" \
  ctest --test-dir "$root/build-sanitize" --output-on-failure --parallel "$jobs" --timeout 1800

if command -v clang++ > /dev/null 2>&1; then
  echo "== libFuzzer targets, 30 s each"
  "$root/deploy/fuzz.sh" 30
fi
