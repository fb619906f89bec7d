#!/usr/bin/env bash
# An SROS2 keystore for the pgame nodes with openssl only (no ROS installation): the layout
# `ros2 security create_keystore` and `create_enclave` make, so rcl-style nodes (pgame's, or
# rclcpp/rclpy ones over Fast DDS) find their files the same way.
#
#   bash launch_scripts/create_keystore.sh KEYSTORE
#       the keystore (one CA for both roles, as sros2 does), the domain governance and the
#       enclaves /pgame_planner, /pgame_traffic and /pgame_observer (read-only: `pgame topic`)
#   bash launch_scripts/create_keystore.sh KEYSTORE ENCLAVE PUBLISH SUBSCRIBE
#       one more enclave in an existing keystore; PUBLISH and SUBSCRIBE are comma-separated
#       DDS topic names or patterns (`rt/ego/state`, `rq/my_node/*`; empty: none)
#
# Then run a node with ROS_SECURITY_KEYSTORE=KEYSTORE ROS_SECURITY_ENABLE=true
# ROS_SECURITY_STRATEGY=Enforce and `--ros-args --enclave /pgame_planner` (or
# ROS_SECURITY_ENCLAVE_OVERRIDE=/pgame_planner).
#
# Layout (symlinks as sros2 makes them):
#   public/ca.cert.pem, identity_ca.cert.pem -> ca.cert.pem, permissions_ca.cert.pem -> ca.cert.pem
#   private/ca.key.pem, identity_ca.key.pem -> ca.key.pem, permissions_ca.key.pem -> ca.key.pem
#   enclaves/governance.xml, governance.p7s
#   enclaves/<enclave>/cert.pem key.pem permissions.xml permissions.p7s
#                      identity_ca.cert.pem permissions_ca.cert.pem governance.p7s (symlinks)
#
# Governance: no unauthenticated participant may join (allow_unauthenticated_participants
# false, enable_join_access_control true), discovery and liveliness encrypted, RTPS messages
# signed, every topic's discovery, data and metadata encrypted and its reads and writes
# checked against the permissions (sros2's defaults; RustDDS parses and applies all of them).
# Permissions: only the planner may publish rt/ego/command, only the traffic node
# rt/ego/state, rt/traffic/vehicles and rt/clock; the grants name the default topic names,
# so a node remapped onto other names needs its own enclave.
set -euo pipefail

usage() { sed -n '2,15p' "$0" >&2; exit 2; }
[ $# -eq 1 ] || [ $# -eq 4 ] || usage
KS="$1"
DOMAINS_MAX=230  # highest ROS_DOMAIN_ID ros2 allows on Linux
DAYS=3650

xml_topics() {  # comma-separated list -> <topic> lines (patterns kept: no globbing)
  local IFS=,
  set -f
  for t in $1; do
    [ -n "$t" ] && printf '            <topic>%s</topic>\n' "$t"
  done
  set +f
}

newkey() {  # an EC P-256 key in PKCS#8 PEM, as sros2 writes them (RustDDS reads no other form)
  (umask 077 && openssl genpkey -algorithm EC -pkeyopt ec_paramgen_curve:P-256 -out "$1")
}

sign() {  # sign IN OUT: S/MIME (clear-signed, text) by the permissions CA, as sros2 does
  openssl smime -sign -text -in "$1" -out "$2" \
    -signer "$KS/public/permissions_ca.cert.pem" -inkey "$KS/private/permissions_ca.key.pem"
}

create_keystore() {
  if [ -e "$KS/public/ca.cert.pem" ]; then
    echo "create_keystore.sh: $KS already holds a keystore" >&2
    exit 1
  fi
  mkdir -p "$KS/public" "$KS/private" "$KS/enclaves"
  chmod 700 "$KS/private"
  newkey "$KS/private/ca.key.pem"
  openssl req -x509 -new -key "$KS/private/ca.key.pem" -sha256 -days "$DAYS" \
    -subj "/CN=sros2CA" -addext "basicConstraints=critical,CA:true,pathlen:1" \
    -out "$KS/public/ca.cert.pem"
  for role in identity_ca permissions_ca; do
    ln -s ca.cert.pem "$KS/public/$role.cert.pem"
    ln -s ca.key.pem "$KS/private/$role.key.pem"
  done
  cat >"$KS/enclaves/governance.xml" <<EOF
<?xml version="1.0" encoding="UTF-8"?>
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_governance.xsd">
  <domain_access_rules>
    <domain_rule>
      <domains>
        <id_range>
          <min>0</min>
          <max>$DOMAINS_MAX</max>
        </id_range>
      </domains>
      <allow_unauthenticated_participants>false</allow_unauthenticated_participants>
      <enable_join_access_control>true</enable_join_access_control>
      <discovery_protection_kind>ENCRYPT</discovery_protection_kind>
      <liveliness_protection_kind>ENCRYPT</liveliness_protection_kind>
      <rtps_protection_kind>SIGN</rtps_protection_kind>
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
EOF
  sign "$KS/enclaves/governance.xml" "$KS/enclaves/governance.p7s"
}

# create_enclave NAME PUBLISH SUBSCRIBE
create_enclave() {
  local name="$1" pub="$2" sub="$3"
  case "$name" in
    /*) ;;
    *) echo "create_keystore.sh: enclave names are absolute, like /pgame_planner" >&2; exit 2 ;;
  esac
  [ -e "$KS/public/ca.cert.pem" ] || { echo "create_keystore.sh: no keystore in $KS" >&2; exit 1; }
  local dir="$KS/enclaves${name}"
  mkdir -p "$dir"
  # Relative symlinks back to the keystore root, as sros2 makes them.
  local up
  up="$(realpath --relative-to="$dir" "$KS")"
  ln -sf "$up/public/identity_ca.cert.pem" "$dir/identity_ca.cert.pem"
  ln -sf "$up/public/permissions_ca.cert.pem" "$dir/permissions_ca.cert.pem"
  ln -sf "$up/enclaves/governance.p7s" "$dir/governance.p7s"
  newkey "$dir/key.pem"
  # -subj separates RDNs with "/": escape the ones in the enclave name.
  openssl req -new -key "$dir/key.pem" -subj "/CN=${name//\//\\/}" -out "$dir/req.pem"
  openssl x509 -req -in "$dir/req.pem" -sha256 -days "$DAYS" -set_serial "0x$(openssl rand -hex 8)" \
    -CA "$KS/public/identity_ca.cert.pem" -CAkey "$KS/private/identity_ca.key.pem" \
    -out "$dir/cert.pem" 2>/dev/null
  rm -f "$dir/req.pem"
  local not_before not_after
  not_before="$(date -u +%Y-%m-%dT%H:%M:%S)"
  not_after="$(date -u -d "+$DAYS days" +%Y-%m-%dT%H:%M:%S)"
  cat >"$dir/permissions.xml" <<EOF
<?xml version="1.0" encoding="UTF-8"?>
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_permissions.xsd">
  <permissions>
    <grant name="$name">
      <subject_name>CN=$name</subject_name>
      <validity>
        <not_before>$not_before</not_before>
        <not_after>$not_after</not_after>
      </validity>
      <allow_rule>
        <domains>
          <id_range>
            <min>0</min>
            <max>$DOMAINS_MAX</max>
          </id_range>
        </domains>
        <publish>
          <topics>
$(xml_topics "$pub")
          </topics>
        </publish>
        <subscribe>
          <topics>
$(xml_topics "$sub")
          </topics>
        </subscribe>
      </allow_rule>
      <default>DENY</default>
    </grant>
  </permissions>
</dds>
EOF
  sign "$dir/permissions.xml" "$dir/permissions.p7s"
  echo "enclave $name: $dir"
}

if [ $# -eq 4 ]; then
  create_enclave "$2" "$3" "$4"
  exit 0
fi

create_keystore
# What every pgame ROS 2 node publishes and reads besides its own topics: the node graph,
# /rosout and /parameter_events.
COMMON_PUB="ros_discovery_info,rt/rosout,rt/parameter_events"
COMMON_SUB="ros_discovery_info,rt/parameter_events"
# Each node answers its own parameter services (rq/<node>/..., rr/<node>/...).
create_enclave /pgame_planner \
  "rt/ego/command,rt/planner/status,rt/planner/path,rt/planner/markers,rt/planner/map,rt/planner/trajectory,rt/control/command/control_cmd,rt/diagnostics,rr/pgame_planner/*,$COMMON_PUB" \
  "rt/ego/state,rt/traffic/vehicles,rt/localization/kinematic_state,rt/perception/object_recognition/objects,rt/perception/object_recognition/tracking/objects,rt/clock,rq/pgame_planner/*,$COMMON_SUB"
create_enclave /pgame_traffic \
  "rt/ego/state,rt/traffic/vehicles,rt/clock,rt/diagnostics,rr/pgame_traffic/*,$COMMON_PUB" \
  "rt/ego/command,rt/planner/status,rq/pgame_traffic/*,$COMMON_SUB"
# A monitor (`pgame topic echo`): reads every topic, publishes none of the nodes' topics
# (only its own parameter service replies: the tool's node is pgame_topic_<verb>_<pid>).
create_enclave /pgame_observer "rr/pgame_topic_*,$COMMON_PUB" "*"
echo "keystore: $KS"
