#!/usr/bin/env bash
# DDS-Security identities for Momentum (Fast DDS builtin plugins: PKI-DH authentication,
# Access-Permissions access control, AES-GCM-GMAC encryption), made with openssl.
#
#   identities.sh init DIR                 a CA, the governance document, and the identities
#                                          `momentumd` (role daemon) and `momentum-controller`
#   identities.sh issue DIR NAME [ROLE]    a new identity; ROLE: client (default), monitor, daemon,
#                                          controller
#   identities.sh revoke DIR NAME          revoke NAME's certificate (CRL) and drop its grant
#
# Each identity gets DIR/identities/NAME/{key.pem,cert.pem,profile.xml}; profile.xml is the secure
# Fast DDS profile to name in momentumd.pbtxt, controller.pbtxt or `momentum --profile`. The CA key
# (DIR/ca/ca.key) signs certificates and the governance and permissions documents: keep it off the
# robots. After issue or revoke, copy DIR/permissions.p7s and DIR/ca/crl.pem to every host and
# restart the participants: Fast DDS reads them when a participant is created.
#
# Roles (what each may publish / subscribe to; everything else is denied):
#   daemon      plan results, status, progress, joint trajectories / plan requests, cancels, joint states
#   controller  joint states, tracking reports and summaries / joint trajectories
#   client      plan requests, cancels / plan results, status, progress, tracking reports and summaries
#   monitor     nothing / status, tracking summaries (a dashboard: sees that the fleet runs, not plans)
set -euo pipefail

usage() { sed -n '2,23p' "$0" >&2; exit 2; }
[ $# -ge 2 ] || usage
command=$1 dir=$2
shift 2
ca=$dir/ca
days=3650

topics_xml() { for t in "$@"; do printf '            <topic>%s</topic>\n' "$t"; done; }

# The Plan action (/momentum/plan) and the GetPlan service (/momentum/get_plan) as rmw_fastrtps lays
# them out: what their server writes and reads.
action_server_pub=(rr/momentum/plan/_action/send_goalReply rr/momentum/plan/_action/get_resultReply
                   rr/momentum/plan/_action/cancel_goalReply rt/momentum/plan/_action/feedback
                   rt/momentum/plan/_action/status rr/momentum/get_planReply)
action_server_sub=(rq/momentum/plan/_action/send_goalRequest rq/momentum/plan/_action/get_resultRequest
                   rq/momentum/plan/_action/cancel_goalRequest rq/momentum/get_planRequest)

grant_xml() {  # grant_xml NAME ROLE
  local name=$1 role=$2 pub=() sub=()
  # Every role: the ROS 2 graph (ros_discovery_info, as sros2 grants it), then its own topics.
  case $role in
    daemon)
      pub=(ros_discovery_info rt/momentum/planner_status rt/momentum/progress rt/momentum/joint_trajectory
           rt/arm_controller/joint_trajectory rt/momentum/base_trajectory rt/momentum/plan_markers rt/robot_description
           "${action_server_pub[@]}")
      sub=(rt/momentum/plan_request rt/momentum/cancel rt/momentum/client_liveliness rt/momentum/robot_state rt/momentum/planner_status
           "${action_server_sub[@]}") ;;
    controller)
      pub=(ros_discovery_info rt/joint_states rt/momentum/robot_state rt/tf rt/tf_static rt/momentum/tracking_report
           rt/momentum/tracking_summary)
      sub=(rt/momentum/joint_trajectory) ;;
    client)
      pub=(ros_discovery_info rt/momentum/plan_request rt/momentum/cancel rt/momentum/client_liveliness "${action_server_sub[@]}")
      sub=(rt/momentum/planner_status rt/momentum/progress rt/momentum/tracking_report
           rt/momentum/tracking_summary "${action_server_pub[@]}") ;;
    monitor)
      pub=(ros_discovery_info)
      sub=(rt/momentum/planner_status rt/momentum/tracking_summary) ;;
    *) echo "identities.sh: unknown role '$role' (daemon, controller, client, monitor)" >&2; exit 2 ;;
  esac
  cat <<XML
    <grant name="$name">
      <subject_name>CN=$name,O=Momentum</subject_name>
      <validity>
        <not_before>$(date -u +%Y-%m-%dT%H:%M:%S)</not_before>
        <not_after>$(date -u -d "+$days days" +%Y-%m-%dT%H:%M:%S)</not_after>
      </validity>
      <allow_rule>
        <domains><id_range><min>0</min><max>232</max></id_range></domains>
XML
  if [ ${#pub[@]} -gt 0 ]; then
    printf '        <publish>\n          <topics>\n'; topics_xml "${pub[@]}"; printf '          </topics>\n        </publish>\n'
  fi
  printf '        <subscribe>\n          <topics>\n'; topics_xml "${sub[@]}"; printf '          </topics>\n        </subscribe>\n'
  # Plan results: each client's in its own partition (transport::clientPartition). The daemon
  # writes in any client's; a client reads only in its own identity's: under this profile its
  # client ids are NAME-<its GUID> (the profile's momentum.identity), so no identity reads another's plans.
  case $role in
    daemon) printf '        <publish>\n          <topics>\n'; topics_xml rt/momentum/plan_result
            printf '          </topics>\n          <partitions><partition>momentum_client_*</partition></partitions>\n        </publish>\n' ;;
    client) printf '        <subscribe>\n          <topics>\n'; topics_xml rt/momentum/plan_result
            printf '          </topics>\n          <partitions><partition>momentum_client_%s-*</partition></partitions>\n        </subscribe>\n' "$name" ;;
  esac
  cat <<XML
      </allow_rule>
      <default>DENY</default>
    </grant>
XML
}

sign() {  # sign IN.xml OUT.p7s: S/MIME with the CA, as the Access-Permissions plugin expects
  openssl smime -sign -in "$1" -text -out "$2" -signer "$ca/ca.pem" -inkey "$ca/ca.key" 2>/dev/null
}

sign_permissions() {
  { printf '<?xml version="1.0" encoding="UTF-8"?>\n<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance">\n  <permissions>\n'
    cat "$dir"/grants/*.xml
    printf '  </permissions>\n</dds>\n'; } > "$dir/permissions.xml"
  sign "$dir/permissions.xml" "$dir/permissions.p7s"
}

openssl_conf() {
  cat > "$ca/openssl.cnf" <<CNF
[ ca ]
default_ca = momentum_ca
[ momentum_ca ]
dir = $(cd "$ca" && pwd)
database = \$dir/index.txt
serial = \$dir/serial
crlnumber = \$dir/crlnumber
new_certs_dir = \$dir/issued
certificate = \$dir/ca.pem
private_key = \$dir/ca.key
default_md = sha256
default_days = $days
default_crl_days = $days
policy = anything
unique_subject = no
[ anything ]
organizationName = supplied
commonName = supplied
[ participant ]
basicConstraints = CA:FALSE
keyUsage = digitalSignature, keyAgreement
CNF
}

make_crl() { openssl ca -config "$ca/openssl.cnf" -gencrl -out "$ca/crl.pem" 2>/dev/null; }

profile_xml() {  # profile_xml NAME: shm.xml's transports plus the security properties
  local id; id=$(cd "$dir/identities/$1" && pwd)
  local root; root=$(cd "$dir" && pwd)
  local props=(
    dds.sec.auth.plugin builtin.PKI-DH
    dds.sec.auth.builtin.PKI-DH.identity_ca "file://$root/ca/ca.pem"
    dds.sec.auth.builtin.PKI-DH.identity_certificate "file://$id/cert.pem"
    dds.sec.auth.builtin.PKI-DH.private_key "file://$id/key.pem"
    dds.sec.auth.builtin.PKI-DH.identity_crl "file://$root/ca/crl.pem"
    dds.sec.access.plugin builtin.Access-Permissions
    dds.sec.access.builtin.Access-Permissions.permissions_ca "file://$root/ca/ca.pem"
    dds.sec.access.builtin.Access-Permissions.governance "file://$root/governance.p7s"
    dds.sec.access.builtin.Access-Permissions.permissions "file://$root/permissions.p7s"
    dds.sec.crypto.plugin builtin.AES-GCM-GMAC
    momentum.identity "$1")  # a client's id begins with it: its results' partition (grant_xml)
  cat <<XML
<?xml version="1.0" encoding="UTF-8" ?>
<!-- Secure profile of the identity $1 (made by deploy/security/identities.sh): authenticated,
     access-controlled and encrypted; shared memory and loopback UDP as in config/fastdds/shm.xml.
     For several hosts, replace the UDP transport's whitelist and the initial peers. -->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>secure_shm</transport_id>
        <type>SHM</type>
        <segment_size>8388608</segment_size>
      </transport_descriptor>
      <transport_descriptor>
        <transport_id>secure_udp</transport_id>
        <type>UDPv4</type>
        <maxInitialPeersRange>64</maxInitialPeersRange>
        <interfaceWhiteList><address>127.0.0.1</address></interfaceWhiteList>
      </transport_descriptor>
    </transport_descriptors>
    <participant profile_name="momentum_secure" is_default_profile="true">
      <rtps>
        <userTransports>
          <transport_id>secure_shm</transport_id>
          <transport_id>secure_udp</transport_id>
        </userTransports>
        <useBuiltinTransports>false</useBuiltinTransports>
        <builtin>
          <initialPeersList><locator><udpv4><address>127.0.0.1</address></udpv4></locator></initialPeersList>
          <metatrafficUnicastLocatorList><locator><udpv4><address>127.0.0.1</address></udpv4></locator></metatrafficUnicastLocatorList>
        </builtin>
        <propertiesPolicy>
          <properties>
XML
  for ((i = 0; i < ${#props[@]}; i += 2)); do
    printf '            <property><name>%s</name><value>%s</value></property>\n' "${props[i]}" "${props[i + 1]}"
  done
  cat <<XML
          </properties>
        </propertiesPolicy>
      </rtps>
    </participant>
  </profiles>
</dds>
XML
}

issue() {  # issue NAME ROLE
  local name=$1 role=${2:-client}
  [[ $name =~ ^[A-Za-z0-9][A-Za-z0-9._-]{0,63}$ ]] || { echo "identities.sh: bad identity name '$name'" >&2; exit 2; }
  [ -f "$ca/ca.key" ] || { echo "identities.sh: no CA in $dir (run init first)" >&2; exit 2; }
  [ ! -e "$dir/identities/$name" ] || { echo "identities.sh: identity '$name' exists in $dir" >&2; exit 2; }
  grant_xml "$name" "$role" > "$dir/grants/$name.xml.tmp"   # checks the role before anything is made
  local id=$dir/identities/$name
  mkdir -p "$id"
  openssl ecparam -name prime256v1 -genkey -noout -out "$id/key.pem"
  openssl req -new -key "$id/key.pem" -subj "/O=Momentum/CN=$name" -out "$id/request.csr"
  openssl ca -batch -config "$ca/openssl.cnf" -extensions participant -in "$id/request.csr" -out "$id/cert.pem" \
    -notext 2>/dev/null
  rm "$id/request.csr"
  chmod 600 "$id/key.pem"
  mv "$dir/grants/$name.xml.tmp" "$dir/grants/$name.xml"
  sign_permissions
  profile_xml "$name" > "$id/profile.xml"
  echo "issued $name ($role): $id/profile.xml"
}

case $command in
  init)
    [ ! -e "$ca/ca.key" ] || { echo "identities.sh: $dir already has a CA" >&2; exit 2; }
    mkdir -p "$ca/issued" "$dir/grants" "$dir/identities"
    : > "$ca/index.txt"
    echo 1000 > "$ca/serial"
    echo 1000 > "$ca/crlnumber"
    openssl_conf
    openssl ecparam -name prime256v1 -genkey -noout -out "$ca/ca.key"
    chmod 600 "$ca/ca.key"
    openssl req -x509 -new -key "$ca/ca.key" -sha256 -days "$days" -subj "/O=Momentum/CN=Momentum CA" \
      -out "$ca/ca.pem"
    cat > "$dir/governance.xml" <<XML
<?xml version="1.0" encoding="UTF-8"?>
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance">
  <domain_access_rules>
    <domain_rule>
      <domains><id_range><min>0</min><max>232</max></id_range></domains>
      <allow_unauthenticated_participants>false</allow_unauthenticated_participants>
      <enable_join_access_control>true</enable_join_access_control>
      <discovery_protection_kind>ENCRYPT</discovery_protection_kind>
      <liveliness_protection_kind>ENCRYPT</liveliness_protection_kind>
      <rtps_protection_kind>ENCRYPT</rtps_protection_kind>
      <topic_access_rules>
        <topic_rule>
          <topic_expression>*</topic_expression>
          <enable_discovery_protection>true</enable_discovery_protection>
          <enable_liveliness_protection>true</enable_liveliness_protection>
          <enable_read_access_control>true</enable_read_access_control>
          <enable_write_access_control>true</enable_write_access_control>
          <metadata_protection_kind>ENCRYPT</metadata_protection_kind>
          <data_protection_kind>ENCRYPT</data_protection_kind>
        </topic_rule>
      </topic_access_rules>
    </domain_rule>
  </domain_access_rules>
</dds>
XML
    sign "$dir/governance.xml" "$dir/governance.p7s"
    make_crl
    issue momentumd daemon
    issue momentum-controller controller
    ;;
  issue)
    [ $# -ge 1 ] || usage
    issue "$1" "${2:-client}"
    ;;
  revoke)
    [ $# -ge 1 ] || usage
    name=$1
    [ -f "$dir/identities/$name/cert.pem" ] || { echo "identities.sh: no identity '$name' in $dir" >&2; exit 2; }
    openssl ca -config "$ca/openssl.cnf" -revoke "$dir/identities/$name/cert.pem" 2>/dev/null
    make_crl
    rm -f "$dir/grants/$name.xml"
    sign_permissions
    echo "revoked $name: distribute $dir/ca/crl.pem and $dir/permissions.p7s, then restart the participants"
    ;;
  *) usage ;;
esac
