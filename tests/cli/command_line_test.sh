#!/usr/bin/env bash
# The three binaries' command line as a user meets it: --help on every command and subcommand (with
# its usage line and an example), --version with the git revision, errors that name the option and
# the value, the documented exit codes, --json that parses, and the in-process progress line, which
# is drawn on a terminal only.
# usage: command_line_test.sh MOMENTUM MOMENTUMD CONTROLLER CONFIG_DIR
set -uo pipefail
source "$(dirname "$0")/../support/checks.sh"
momentum=$1 momentumd=$2 controller=$3 config=$4

# exit_is NAME CODE COMMAND...: runs it (stdout, stderr to $work/out, $work/err), checks the exit code.
exit_is() {
  local name=$1 code=$2
  shift 2
  "$@" > "$work/out" 2> "$work/err"
  local rc=$?
  if [ "$rc" = "$code" ]; then echo "ok   $name: exit $rc"; else
    echo "FAIL $name: exit $rc, not $code"; cat "$work/out" "$work/err"; failures=$((failures + 1)); fi
}

for cmd in model "model inspect" plan demo bench submit status load bench-daemon report; do
  exit_is "momentum $cmd --help" 0 $momentum $cmd --help
  check "momentum $cmd --help: usage" "$work/out" "^Usage: momentum $cmd "
  check "momentum $cmd --help: exit codes" "$work/out" "^exit codes: 0 done"
  [ "$cmd" = model ] || check "momentum $cmd --help: an example" "$work/out" "^ +momentum $cmd "
done
for cmd in run serve design-gains bench; do
  exit_is "momentum-controller $cmd --help" 0 $controller $cmd --help
  check "momentum-controller $cmd --help: usage" "$work/out" "^Usage: momentum-controller $cmd "
  check "momentum-controller $cmd --help: an example" "$work/out" "^ +momentum-controller $cmd "
done
exit_is "momentumd --help" 0 $momentumd --help
check "momentumd --help: options" "$work/out" "--workers"
check "momentumd --help: an example" "$work/out" "^ +momentumd --domain"

for b in "$momentum" "$momentumd" "$controller"; do
  name=$(basename "$b")
  exit_is "$name --version" 0 "$b" --version
  check "$name --version: version and git revision" "$work/out" "^$name [0-9]+\.[0-9]+\.[0-9]+ \(git ([0-9a-f]{12}(-modified)?|unknown)\)$"
done

# No command, an unknown command or option, a bad value: exit 2 and a message naming what was wrong.
exit_is "momentum without a command" 2 $momentum
check "momentum without a command: the usage on stderr" "$work/err" "^Usage: momentum "
exit_is "unknown command" 2 $momentum frobnicate
check "unknown command: named" "$work/err" "^momentum: unknown command 'frobnicate'"
exit_is "unknown subcommand" 2 $momentum model frobnicate
check "unknown subcommand: named" "$work/err" "unknown command 'model frobnicate'"
exit_is "unknown option" 2 $momentum plan "$config/tasks/base_goal.pbtxt" --bogus
check "unknown option: named" "$work/err" "^momentum plan: unexpected argument --bogus"
exit_is "a number that is not" 2 $momentum plan "$config/tasks/base_goal.pbtxt" --time-budget abc
check "a number that is not: option and value" "$work/err" "^momentum plan: --time-budget: 'abc' is not a number"
exit_is "a negative budget" 2 $momentum plan "$config/tasks/base_goal.pbtxt" --time-budget -1
check "a negative budget: option and value" "$work/err" "--time-budget: must be > 0, got -1"
exit_is "NaN" 2 $momentum model inspect --qd nan
check "NaN: option and value" "$work/err" "--qd: 'nan' is not finite"
exit_is "a domain out of range" 2 $momentum status --domain 300
check "a domain out of range: option and value" "$work/err" "--domain: must be in \[0, 232\], got 300"
exit_is "a Hessian that does not exist" 2 $momentum plan "$config/tasks/base_goal.pbtxt" --hessian newton
check "a Hessian that does not exist: option and value" "$work/err" "--hessian: newton not in"
exit_is "momentumd: bad workers" 2 $momentumd --workers 0
check "momentumd: bad workers named" "$work/err" "^momentumd: --workers: must be in \[1, 64\], got 0"
sed -e "s#^model: .*#model: \"$config/ballbot/model.pbtxt\"#" -e "s#^max_time_budget: .*#max_time_budget: 5#" \
  "$config/momentumd.pbtxt" > "$work/low_max.pbtxt"
exit_is "momentumd: a maximum budget below the default" 1 $momentumd --config "$work/low_max.pbtxt"
check "momentumd: the budgets named" "$work/err" "max_time_budget \(5.0* s\) is below default_time_budget \(10.0* s\)"
exit_is "controller: a push without its forces" 2 $controller run plan.json --push 1,2
check "controller: the push named" "$work/err" "--push needs START,DURATION,FX,FY,FZ\[,LINK\], got '1,2'"
exit_is "controller: noise needs two numbers" 2 $controller bench --noise 0.1
check "controller: noise named" "$work/err" "--noise: At least 2 required but received 1"

# Exit codes 1 (an error while running) and 3 (a plan that is not OK), and --json.
exit_is "a missing task file" 1 $momentum plan /nonexistent/task.pbtxt
check "a missing task file: named" "$work/err" "cannot open '/nonexistent/task.pbtxt'"
printf 'name: "too_short"\nintervals: 1\ndt: 0.1\n' > "$work/short.pbtxt"
exit_is "a plan that is not OK" 3 $momentum plan "$work/short.pbtxt" --json
python3 -c 'import json,sys; p=json.load(open(sys.argv[1])); assert p["statistics"]["status"]=="INVALID_REQUEST", p; assert p["task_name"]=="too_short"; assert not p.get("knots")' "$work/out" \
  && echo "ok   plan --json: one JSON object with the status" || { echo "FAIL plan --json"; cat "$work/out"; failures=$((failures + 1)); }
# A plan that is OK but misses its goal says so in its summary.
{ grep -v "position {" "$config/tasks/reach_single.pbtxt"; echo "actuator_limits: IGNORE_LIMITS"; echo "self_collision: ALLOW_COLLISION"; } |
  sed -e 's/^  name: "right"/  name: "right"\n  position { x: 10 y: 1 z: 1 }/' > "$work/far.pbtxt"
exit_is "a goal out of reach" 0 $momentum plan "$work/far.pbtxt" --time-budget 600
check "a goal out of reach: the summary warns" "$work/out" "^reach_single: OK .*; warning: the right end effector ends [0-9.]+ cm from its goal"
exit_is "model inspect --json" 0 $momentum model inspect --json
python3 -c 'import json,sys; m=json.load(open(sys.argv[1])); assert len(m["joint_names"])==19' "$work/out" \
  && echo "ok   model inspect --json parses" || { echo "FAIL model inspect --json"; failures=$((failures + 1)); }
# No daemon on a domain nobody uses here: exit 4, and the JSON says so.
exit_is "status with no daemon" 4 $momentum status --json --domain 231 --timeout 0.3 --profile "$config/fastdds/loopback.xml"
python3 -c 'import json,sys; s=json.load(open(sys.argv[1])); assert s=={"domain":231,"daemons":[]}, s' "$work/out" \
  && echo "ok   status --json: no daemons" || { echo "FAIL status --json"; cat "$work/out"; failures=$((failures + 1)); }

# The progress line: on a terminal (script(1) gives the solve a pseudo-terminal) the iterations are
# drawn while it runs; through a pipe only the summary comes out. The solve must outlast one redraw
# (0.2 s): base_goal's cold solve takes seconds.
script -qec "$momentum plan $config/tasks/base_goal.pbtxt --time-budget 600" /dev/null > "$work/tty" 2>&1
check "a terminal gets the progress line" "$work/tty" "base_goal: iteration [0-9]+, objective"
check "a terminal gets the summary" "$work/tty" "base_goal: OK"
exit_is "a pipe: plan OK" 0 $momentum plan "$config/tasks/base_goal.pbtxt" --time-budget 600
check_not "a pipe gets no progress line" "$work/err" "iteration"
check "a pipe gets the summary" "$work/out" "^base_goal: OK"

finish
