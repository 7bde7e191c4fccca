#!/usr/bin/env bash
# DDS-Security end to end: identities made by deploy/security/identities.sh, momentumd on its secure
# profile. A permitted client gets its plan; a participant with no certificate, one with a
# certificate from another CA, one whose permissions deny it (a monitor), and one whose certificate
# was revoked get nothing and read none of the plans; another permitted client may not read the
# first one's plans (their partitions, by its permissions); the daemon logs the refused ones. With
# tcpdump present, a capture of the secure exchange holds none of the task's text, while the same
# exchange without security does (the check that the capture would see it).
# usage: secure_daemon.sh MOMENTUMD MOMENTUM DDS_PROBE CONFIG_DIR DOMAIN IDENTITIES_SH
set -u
daemon_bin=$1 cli=$2 probe=$3 config=$4 domain=$5 identities=$6
source "$(dirname "$0")/../support/checks.sh"
transport_tasks "$config"

sec=$work/sec
"$identities" init "$sec" > "$work/identities.log" 2>&1 &&
  "$identities" issue "$sec" alice >> "$work/identities.log" 2>&1 &&
  "$identities" issue "$sec" dashboard monitor >> "$work/identities.log" 2>&1 &&
  "$identities" issue "$sec" bob >> "$work/identities.log" 2>&1 &&
  "$identities" issue "$sec" carol >> "$work/identities.log" 2>&1 &&
  "$identities" init "$work/rogue" >> "$work/identities.log" 2>&1 &&
  "$identities" issue "$work/rogue" mallory >> "$work/identities.log" 2>&1 || { cat "$work/identities.log"; exit 1; }
# bob is revoked but keeps the CRL and permissions from before: the daemon's copies must stop him.
bob=$sec/identities/bob
cp "$sec/ca/crl.pem" "$bob/stale-crl.pem"
cp "$sec/permissions.p7s" "$bob/stale-permissions.p7s"
sed -i -e "s#file://[^<]*/ca/crl.pem#file://$bob/stale-crl.pem#" -e "s#file://[^<]*/permissions.p7s#file://$bob/stale-permissions.p7s#" \
  "$bob/profile.xml"
"$identities" revoke "$sec" bob >> "$work/identities.log" 2>&1 || { cat "$work/identities.log"; exit 1; }
check "revocation lists bob in the CRL" <(openssl crl -in "$sec/ca/crl.pem" -noout -text) "Serial Number"
check_not "revocation drops bob's grant" "$sec/permissions.xml" "CN=bob,"
"$identities" issue "$sec" 'bad name!' > "$work/bad_name" 2>&1
check "an identity name that is not a name is refused" "$work/bad_name" "bad identity name"
"$identities" issue "$sec" eve superuser > "$work/bad_role" 2>&1
check "an unknown role is refused" "$work/bad_role" "unknown role 'superuser'"

daemon_config "$config" "$sec/identities/momentumd/profile.xml" "$work/momentumd.pbtxt"
"$daemon_bin" --config "$work/momentumd.pbtxt" --domain "$domain" --workers 1 --daemon-id secure > "$work/daemon.log" 2>&1 &
pids+=($!)

# The intruders listen and try to submit while alice plans.
declare -A intruder=(
  [no_certificate]=$config/fastdds/loopback.xml
  [other_ca]=$work/rogue/identities/mallory/profile.xml
  [monitor]=$sec/identities/dashboard/profile.xml
  [revoked]=$bob/profile.xml)
probes=()
for who in "${!intruder[@]}"; do
  "$probe" eavesdrop "$domain" "${intruder[$who]}" 25 > "$work/$who.out" 2>/dev/null &
  probes+=($!)
done
# carol, a permitted client, tries to read alice's plans: in the partitions of alice's ids, and in
# every partition; and in her own, where she may read (and alice's plans are not).
carol=$sec/identities/carol/profile.xml
for part in alice 'any:*' own; do
  case $part in alice) p='momentum_client_alice-*' ;; any:*) p='*' ;; own) p='momentum_client_carol-x' ;; esac
  "$probe" eavesdrop "$domain" "$carol" 25 "$p" > "$work/carol_${part%%:*}.out" 2>/dev/null &
  probes+=($!)
done
sleep 2
"$cli" submit "$work/tasks/base_goal.pbtxt" --domain "$domain" --profile "$sec/identities/alice/profile.xml" \
  --timeout 600 > "$work/alice.out" 2>&1
check "the permitted client gets its plan" "$work/alice.out" "^base_goal: OK"
"$cli" submit "$work/tasks/base_goal.pbtxt" --domain "$domain" --profile "$bob/profile.xml" --timeout 8 \
  > "$work/bob.out" 2>&1
check "the revoked client gets no answer" "$work/bob.out" "no momentumd answered"
wait "${probes[@]}"
for who in "${!intruder[@]}"; do
  check "$who: reads no plan results" "$work/$who.out" "^plan results read: 0$"
  check "$who: reads no joint trajectories" "$work/$who.out" "^joint trajectories read: 0$"
  check "$who: its requests reach no daemon" "$work/$who.out" "(matched by a daemon: 0$|plan_request writer: refused)"
done
check "carol: may not read in alice's partitions" "$work/carol_alice.out" "^rt/momentum/plan_result reader: refused"
check "carol: may not read in every partition" "$work/carol_any.out" "^rt/momentum/plan_result reader: refused"
check "carol: reads in her own partition" "$work/carol_own.out" "^rt/momentum/plan_result reader: created"
check "carol: and none of alice's plans there" "$work/carol_own.out" "^plan results read: 0$"
check "alice's client id begins with her identity" "$work/daemon.log" "client=alice-[0-9a-f.|]+ "
check "monitor: may not publish requests" "$work/monitor.out" "^rt/momentum/plan_request writer: refused"
check "monitor: may not read plans" "$work/monitor.out" "^rt/momentum/plan_result reader: refused"
check_not "no intruder's request reached the daemon" "$work/daemon.log" "client=eavesdrop"
check_not "the daemon's permissions grant it the ROS 2 graph" "$work/daemon.log" "not in the ROS 2 graph"
refused=$(grep -c "refused participant" "$work/daemon.log")
# no certificate, other CA, revoked (twice: the probe and bob's submit); the monitor authenticates.
check "the daemon logs the refused participants ($refused)" <(echo "$refused") "^([4-9]|[1-9][0-9]+)$"

if command -v tcpdump > /dev/null && [ "$(id -u)" = 0 ]; then
  # The same request twice, once secure and once not, over UDP only (shared memory is not on the wire).
  sed 's/^name: .*/name: "plaintext-marker-4711"/' "$work/tasks/base_goal.pbtxt" > "$work/marker.pbtxt"
  sed '/<userTransports>/,/<\/userTransports>/{/secure_shm/d}' "$sec/identities/alice/profile.xml" > "$work/alice_udp.xml"
  capture() {  # capture NAME PROFILE DOMAIN
    tcpdump -i lo -U -w "$work/$1.pcap" udp > /dev/null 2>&1 &
    local dump=$!
    sleep 1
    "$cli" submit "$work/marker.pbtxt" --domain "$3" --profile "$2" --timeout 600 > "$work/$1.out" 2>&1
    sleep 1
    kill -INT $dump; wait $dump
    tcpdump -r "$work/$1.pcap" -A 2> /dev/null | grep -c "plaintext-marker-4711" > "$work/$1.hits"
    tcpdump -r "$work/$1.pcap" 2> /dev/null | wc -l > "$work/$1.packets"
  }
  capture secure "$work/alice_udp.xml" "$domain"
  check "secure exchange over UDP planned" "$work/secure.out" "^plaintext-marker-4711: OK"
  check "secure exchange captured ($(cat "$work/secure.packets") packets)" "$work/secure.packets" "^([5-9][0-9]|[1-9][0-9]{2,})$"
  check "no task text on the wire when secure" "$work/secure.hits" "^0$"
  sed -e "s#^fastdds_profile: .*#fastdds_profile: \"$config/fastdds/loopback.xml\"#" "$work/momentumd.pbtxt" > "$work/plain.pbtxt"
  "$daemon_bin" --config "$work/plain.pbtxt" --domain $((domain + 1)) --workers 1 > "$work/plain_daemon.log" 2>&1 &
  pids+=($!)
  sleep 1
  capture plain "$config/fastdds/loopback.xml" $((domain + 1))
  check "the same without security shows the task text" "$work/plain.hits" "^[1-9]"
else
  echo "skip the wire capture: tcpdump not installed or not root"
fi

echo "--- daemon log"; cat "$work/daemon.log"
finish
