#!/usr/bin/env bash
# cmake --install to a prefix, the prefix moved elsewhere: the moved binaries read the moved data
# (not this checkout's), and plan and report from there.
# usage: relocated_install.sh BUILD_DIR
set -u
build=$1
source "$(dirname "$0")/../support/checks.sh"
unset MOMENTUM_CONFIG_DIR

cmake --install "$build" --prefix "$work/first" > "$work/install.out" 2>&1
echo "install exit $?" >> "$work/install.out"
check "cmake --install" "$work/install.out" "^install exit 0$"
mv "$work/first" "$work/moved"
prefix=$work/moved
ls "$prefix/bin" "$prefix/share/momentum/config" "$prefix/share/momentum/report" > "$work/tree.out" 2>&1
for f in momentumd momentum momentum-controller momentumd.pbtxt controller.pbtxt ballbot tasks fastdds viewer.js \
    template.html; do
  check "installed: $f" "$work/tree.out" "^$f$"
done

# Which data a moved binary reads: with the moved model config gone, the error names its path.
mv "$prefix/share/momentum/config/ballbot/model.pbtxt" "$work/model.pbtxt"
"$prefix/bin/momentum" model inspect > "$work/missing.out" 2>&1
check "the moved momentum reads the moved model config" "$work/missing.out" "$prefix/share/momentum/config/ballbot/model.pbtxt"
"$prefix/bin/momentumd" --domain 3 > "$work/missing_daemon.out" 2>&1 &
daemon=$!; pids+=($daemon)
for _ in $(seq 600); do kill -0 "$daemon" 2>/dev/null || break; sleep 0.1; done
check "the moved momentumd reads the moved config" "$work/missing_daemon.out" "$prefix/share/momentum/config"
mv "$work/model.pbtxt" "$prefix/share/momentum/config/ballbot/model.pbtxt"

# A plan and its report, from the moved tree alone.
{ cat "$prefix/share/momentum/config/tasks/reach_single.pbtxt"; echo "actuator_limits: IGNORE_LIMITS"; \
  echo "self_collision: ALLOW_COLLISION"; } > "$work/task.pbtxt"
"$prefix/bin/momentum" plan "$work/task.pbtxt" --time-budget 600 -o "$work/plan.json" > "$work/plan.out" 2>&1
check "plans from the moved tree" "$work/plan.out" "^reach_single: OK"
# The page and its script come from the moved tree: a marker put into both shows in the report.
echo "<!-- installed template -->" >> "$prefix/share/momentum/report/template.html"
echo "/* installed viewer */" >> "$prefix/share/momentum/report/viewer.js"
"$prefix/bin/momentum" report "$work/plan.json" -o "$work/plan.html" > "$work/report.out" 2>&1
echo "report exit $?" >> "$work/report.out"
check "reports from the moved tree" "$work/report.out" "^report exit 0$"
check "the report's page is the moved template" "$work/plan.html" "installed template"
check "the report's script is the moved viewer" "$work/plan.html" "installed viewer"
# The installed binary names the revision it was built from.
"$prefix/bin/momentum" --version > "$work/version.out" 2>&1
check "the installed momentum has a version and revision" "$work/version.out" "^momentum [0-9.]+ \(git "
finish
