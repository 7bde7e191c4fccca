# Shared by the shell tests (source it): a scratch directory, processes killed on exit, and checks
# that print ok/FAIL lines and count the failures.
#   work      scratch directory, removed on exit
#   pids      processes to kill on exit (append with pids+=($!))
#   check NAME FILE REGEX / check_not NAME FILE REGEX
#   check_count NAME FILE LINE_REGEX COUNT   COUNT lines of FILE match LINE_REGEX (else FILE is shown)
#   daemon_config CONFIG_DIR PROFILE OUT   the shipped momentumd.pbtxt with absolute paths and a CPU
#                                          budget that also holds under the sanitizers
#   start_daemon BIN CONFIG_DIR PROFILE DOMAIN ID WORKERS   momentumd with daemon_config's config in
#                                          the background, logging to $work/daemon.log
#   transport_tasks CONFIG_DIR             $work/tasks/: the paper's task files with the actuator
#                                          limits and self-collision off, for tests of the transport
#                                          and the job logic (not of the plans' physics): 2-3x cheaper
#                                          solves under ASan
#   finish    prints the count and exits non-zero on any failure
work=$(mktemp -d)
pids=()
failures=0
cleanup() { for p in "${pids[@]}"; do kill -KILL "$p" 2>/dev/null; done; rm -rf "$work"; }
trap cleanup EXIT

check() {
  if grep -qE -- "$3" "$2"; then echo "ok   $1"; else echo "FAIL $1: expected /$3/ in:"; cat "$2"; failures=$((failures + 1)); return 1; fi
}
check_count() {
  local n
  n=$(grep -cE -- "$3" "$2")
  if [ "$n" = "$4" ]; then echo "ok   $1"; else echo "FAIL $1: $n lines, not $4, match /$3/ in:"; cat "$2"; failures=$((failures + 1)); return 1; fi
}
check_not() {
  if grep -qE -- "$3" "$2"; then echo "FAIL $1: unexpected /$3/ in:"; cat "$2"; failures=$((failures + 1)); else echo "ok   $1"; fi
}

daemon_config() {
  sed -e "s#^model: .*#model: \"$1/ballbot/model.pbtxt\"#" -e "s#^fastdds_profile: .*#fastdds_profile: \"$2\"#" \
      -e "s#^default_time_budget: .*#default_time_budget: 600#" -e "s#^max_time_budget: .*#max_time_budget: 3600#" "$1/momentumd.pbtxt" > "$3"
}

start_daemon() {
  daemon_config "$2" "$3" "$work/momentumd.pbtxt"
  "$1" --config "$work/momentumd.pbtxt" --domain "$4" --workers "$6" --daemon-id "$5" > "$work/daemon.log" 2>&1 &
  pids+=($!)
}

transport_tasks() {
  mkdir -p "$work/tasks"
  for t in reach_single reach_double base_goal; do
    { cat "$1/tasks/$t.pbtxt"; echo "actuator_limits: IGNORE_LIMITS"; echo "self_collision: ALLOW_COLLISION"; } \
      > "$work/tasks/$t.pbtxt"
  done
}

finish() {
  echo "$failures failure(s)"
  [ "$failures" -eq 0 ]
  exit
}
