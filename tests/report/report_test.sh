#!/usr/bin/env bash
# A plan, executed on the simulator with a tracking log, then reported; headless Chromium checks
# the page (report/test/report_test.mjs). The screenshot stays in ARTIFACTS.
# usage: report_test.sh MOMENTUM CONTROLLER CONFIG_DIR REPORT_DIR ARTIFACTS
set -eu
cli=$1 controller=$2 config=$3 report_dir=$4 artifacts=$5
mkdir -p "$artifacts"
"$cli" plan "$config/tasks/base_goal.pbtxt" --time-budget 600 -o "$artifacts/base_goal.json"
"$controller" run "$artifacts/base_goal.json" --log "$artifacts/base_goal_tracking.json" 2>/dev/null
"$cli" report "$artifacts/base_goal.json" --tracking "$artifacts/base_goal_tracking.json" -o "$artifacts/base_goal.html"
cd "$report_dir"
node test/report_test.mjs "$artifacts/base_goal.html" "$artifacts/base_goal_report.png"
