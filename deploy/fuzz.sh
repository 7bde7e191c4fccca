#!/usr/bin/env bash
# Builds the libFuzzer targets with clang (ASan, UBSan, coverage) into build-fuzz/ and runs each
# for a bounded time from its corpus in tests/fuzz/corpus/ (new inputs go to a scratch copy, so the
# repository's corpus only changes by hand). Exit status non-zero on any crash, leak or timeout.
# usage: deploy/fuzz.sh [SECONDS_PER_TARGET]   (default 60)
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
seconds="${1:-60}"
build="$root/build-fuzz"
"$root/deploy/install-deps.sh"
cmake -S "$root" -B "$build" -G Ninja -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DMOMENTUM_FUZZ=ON -DMOMENTUM_BUILD_TESTS=OFF -DMOMENTUM_BUILD_BENCHMARKS=OFF > /dev/null
cmake --build "$build" --target task_file_fuzzer plan_request_fuzzer
scratch="$(mktemp -d)"
trap 'rm -rf "$scratch"' EXIT
for target in task_file plan_request; do
  mkdir -p "$scratch/$target"
  cp "$root/tests/fuzz/corpus/$target"/* "$scratch/$target/"
  echo "== ${target}_fuzzer for $seconds s"
  # new_delete_type_mismatch: Debian's libfastrtps 2.9.1 trips it in its own code.
  ASAN_OPTIONS=detect_leaks=1:new_delete_type_mismatch=0 "$build/tests/fuzz/${target}_fuzzer" \
    -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len=65536 -print_final_stats=1 \
    -artifact_prefix="$scratch/" "$scratch/$target" 2>&1 | grep -E "^#[0-9]+ *(INITED|DONE)|stat::number_of_executed_units|ERROR|SUMMARY" || true
  if ls "$scratch"/crash-* "$scratch"/leak-* "$scratch"/timeout-* > /dev/null 2>&1; then
    echo "fuzz: ${target}_fuzzer found a failing input:"; ls "$scratch"/crash-* "$scratch"/leak-* "$scratch"/timeout-* 2>/dev/null
    exit 1
  fi
done
echo "fuzz: no crash, leak or timeout"
