#!/usr/bin/env bash
# Several daemons on one domain, and participants that pretend to be daemons:
# 1. two daemons with one id: the younger stops (exit 1, the reason named), the older serves on, and
#    made-up heartbeats under a running daemon's id do not stop it;
# 2. a request that names no daemon is planned by one of two daemons and answered once (each
#    daemon planned it, and the client got two answers, until 2026-12-24); one for a daemon that
#    nobody has heard is answered INVALID_REQUEST by one of them (it went unanswered);
# 3. a daemon of another robot model gets none of this model's jobs (a client asks for its own
#    model; 2 of 10 jobs went to the other daemon and failed "unknown end effector"), and one that
#    asks for that model gets it;
# 4. made-up heartbeats (20 fakes, and 5 more whose participant also reads the request topic but
#    never answers) do not take jobs: each job reaches the real daemon (6 of 10 went to fakes and
#    timed out after 20 s).
# usage: shared_daemons.sh MOMENTUMD MOMENTUM DDS_PROBE CONFIG_DIR DOMAIN
set -u
daemon_bin=$1 cli=$2 probe=$3 config=$4 domain=$5
profile=$config/fastdds/loopback.xml
source "$(dirname "$0")/../support/checks.sh"
transport_tasks "$config"
daemon_config "$config" "$profile" "$work/momentumd.pbtxt"
run_daemon() {  # ID LOG [CONFIG]
  "$daemon_bin" --config "${3:-$work/momentumd.pbtxt}" --domain "$domain" --workers 1 --daemon-id "$1" > "$2" 2>&1 &
  pids+=($!)
}
submit() { "$cli" submit "$1" --domain "$domain" --profile "$profile" --timeout 300 "${@:2}"; }
wait_ready() { for _ in $(seq 600); do grep -q "ready" "$1" && return; sleep 0.1; done; }

# 1. One id, two daemons.
run_daemon shared "$work/a.log"
wait_ready "$work/a.log"
"$daemon_bin" --config "$work/momentumd.pbtxt" --domain "$domain" --workers 1 --daemon-id shared > "$work/dup.log" 2>&1
echo "exit $?" >> "$work/dup.log"
check "the second daemon with the id stops, exit 1" "$work/dup.log" "^exit 1$"
check "and says why" "$work/dup.log" "daemon id 'shared' is already used by another momentumd on domain $domain .*give each daemon its own --daemon-id"
check "the first one logs the duplicate" "$work/a.log" "another participant sends heartbeats under this daemon's id 'shared'"
submit "$work/tasks/base_goal.pbtxt" > "$work/after_dup.out" 2>&1
check "the first one still serves" "$work/after_dup.out" "^base_goal: OK"
# A heartbeat under a running daemon's id, claiming to be older, does not stop it (any participant
# can publish one): only a daemon that is starting gives way.
sleep 4  # the daemon is past its start
"$probe" fake_daemons "$domain" "$profile" 1 4 "" shared > "$work/impostor.out" 2>&1
submit "$work/tasks/base_goal.pbtxt" > "$work/after_impostor.out" 2>&1
check "an impostor's heartbeats do not stop a running daemon" "$work/after_impostor.out" "^base_goal: OK"
check "and are logged" "$work/a.log" "jobs sent to the id may be planned twice"

# 2. Untargeted requests, two daemons.
run_daemon second "$work/b.log"
wait_ready "$work/b.log"
"$probe" untargeted "$domain" "$profile" 8 20 > "$work/untargeted.out" 2>&1
check "8 untargeted requests: each answered once" "$work/untargeted.out" \
  "^requests: 8, answered: 8, answers: 8, most for one request: 1"
planned=$(cat "$work/a.log" "$work/b.log" | grep -c "client=untargeted started on worker")
echo "untargeted jobs planned: $planned"
[ "$planned" = 8 ] && echo "ok   each planned by one daemon" || { echo "FAIL planned $planned times, not 8"; failures=$((failures + 1)); }

"$probe" untargeted "$domain" "$profile" 4 30 nobody > "$work/nobody.out" 2>&1
check "4 requests for a daemon nobody has heard: each answered once" "$work/nobody.out" \
  "^requests: 4, answered: 4, answers: 4, most for one request: 1"
check_count "INVALID_REQUEST (status 3)" "$work/nobody.out" "^answer: u-[0-9] from (shared|second) status 3$" 4
cat "$work/a.log" "$work/b.log" > "$work/both.log"
check "the target named" "$work/both.log" "target_daemon_id 'nobody' names no daemon heard on this domain"

# 3. A daemon of another model (the same robot, its config changed: another hash) beside them.
mkdir -p "$work/other"
{ cat "$config/ballbot/model.pbtxt"; echo "# another model"; } | sed -e "s#^urdf: \"\\(.*\\)\"#urdf: \"$config/ballbot/\\1\"#" \
  > "$work/other/model.pbtxt"
sed -e "s#^model: .*#model: \"$work/other/model.pbtxt\"#" "$work/momentumd.pbtxt" > "$work/other.pbtxt"
run_daemon other "$work/other.log" "$work/other.pbtxt"
wait_ready "$work/other.log"
"$cli" status --domain "$domain" --profile "$profile" > "$work/status.out" 2>&1
check "status names each daemon's model" "$work/status.out" "^other v.*, model cmu_ballbot \([0-9a-f]{16}\)"
for i in 1 2 3 4 5 6; do submit "$work/tasks/base_goal.pbtxt" >> "$work/model.out" 2>&1; done
check_count "6 jobs of this model planned" "$work/model.out" "^base_goal: OK" 6
check_not "none by the other model's daemon" "$work/other.log" "started on worker"
submit "$work/tasks/base_goal.pbtxt" --model "$work/other/model.pbtxt" > "$work/other_model.out" 2>&1
check "a job for the other model goes to its daemon" "$work/other_model.out" "^running on other"
check "and is planned" "$work/other_model.out" "^base_goal: OK"

# 4. Fake daemons.
hash=$(sed -n 's/^shared v.*model cmu_ballbot (\([0-9a-f]*\)).*/\1/p' "$work/status.out")
"$probe" fake_daemons "$domain" "$profile" 20 600 "$hash" fake- > "$work/fakes.out" 2>&1 &
pids+=($!)
"$probe" fake_daemons "$domain" "$profile" 5 600 "$hash" reading- reads > "$work/fakes_reading.out" 2>&1 &
pids+=($!)
sleep 2
start=$(date +%s.%N)
for i in 1 2 3 4 5 6; do submit "$work/tasks/base_goal.pbtxt" >> "$work/fakes_submit.out" 2>&1; done
echo "6 jobs among fake daemons: $(awk -v a="$start" -v b="$(date +%s.%N)" 'BEGIN { print b - a }') s"
check_count "with 25 fake daemons, 6 of 6 jobs planned" "$work/fakes_submit.out" "^base_goal: OK" 6
check_not "none timed out" "$work/fakes_submit.out" "TIMEOUT"
check_not "none went to a fake (as the jobs' progress says)" "$work/fakes_submit.out" "^(queued|running) on (fake-|reading-)"
finish
