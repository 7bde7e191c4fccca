#!/usr/bin/env bash
# A plan, executed on the simulator with a tracking log, then reported; and a re-planned run of the
# same task (its goal moved, lock-step), reported with its sequence of plans; headless Chromium
# checks each page (report/test/report_test.mjs). The screenshots stay in ARTIFACTS.
# usage: report_test.sh MOMENTUM CONTROLLER CONFIG_DIR REPORT_DIR ARTIFACTS
set -eu
cli=$1 controller=$2 config=$3 report_dir=$4 artifacts=$5
mkdir -p "$artifacts"
"$cli" plan "$config/tasks/base_goal.pbtxt" --time-budget 600 -o "$artifacts/base_goal.json"
"$controller" run "$artifacts/base_goal.json" --log "$artifacts/base_goal_tracking.json" 2>/dev/null
"$cli" report "$artifacts/base_goal.json" --tracking "$artifacts/base_goal_tracking.json" -o "$artifacts/base_goal.html"
# Every solve taken to last no time: the run is the same on any machine; a CPU budget that also
# holds under the sanitizers.
{ cat "$config/tasks/base_goal.pbtxt"; echo "solver { time_budget: 600 }"; } > "$artifacts/base_goal_task.pbtxt"
"$controller" replan "$artifacts/base_goal_task.pbtxt" --intervals 20 --solve-time 0 --move-base-goal 1.0,0,-0.3 \
  -o "$artifacts/base_goal_replanned.json" --log "$artifacts/base_goal_replanned_tracking.json" 2>/dev/null
"$cli" report "$artifacts/base_goal_replanned.json" --tracking "$artifacts/base_goal_replanned_tracking.json" \
  -o "$artifacts/base_goal_replanned.html"
cd "$report_dir"
node test/report_test.mjs "$artifacts/base_goal.html" "$artifacts/base_goal_report.png"
node test/report_test.mjs "$artifacts/base_goal_replanned.html" "$artifacts/base_goal_replanned_report.png" --replans
