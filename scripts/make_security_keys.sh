#!/usr/bin/env bash
# make_security_keys.sh DIR: a DDS Security keystore for the two-host graph, made with
# openssl, in the SROS2 layout (a ROS 2 user's ROS_SECURITY_KEYSTORE works the same way):
#
#   DIR/public/ca.cert.pem            the test CA (identity_ca.cert.pem and
#                                     permissions_ca.cert.pem link to it, as in SROS2)
#   DIR/private/ca.key.pem            its key (identity_ca.key.pem, permissions_ca.key.pem)
#   DIR/enclaves/governance.xml, .p7s the domain's rules, signed by the CA
#   DIR/enclaves/<name>/              one enclave per identity: cert.pem, key.pem,
#                                     identity_ca.cert.pem, permissions_ca.cert.pem,
#                                     governance.p7s, permissions.xml, permissions.p7s
#
# Enclaves: vision_host (camera, VIO, mapper, planner), motion_host (robot, controller)
# and operator (reads every topic, may command /controller/walk; for `footfall topic
# --enclave operator`). The governance refuses unauthenticated participants, checks every
# joining participant's permissions, encrypts discovery, liveliness and every topic's
# data, and signs every RTPS message. The permissions list exactly the topics each host's
# containers in launch_configs/default.yaml write and read (DDS names, "rt/..."); anything
# else is denied, so only the vision host may publish maps and plans, only the motion host
# requests, robot state, world state and /clock.
#
# Test keys: the CA key sits unencrypted beside the certificates. For a real robot keep
# private/ off the robot and give each host only its enclave.
set -euo pipefail

usage() { echo "usage: $0 DIR   (DIR must not exist yet, or be empty)" >&2; exit 2; }
[ $# -eq 1 ] || usage
DIR=$1
if [ -e "$DIR" ] && [ -n "$(ls -A "$DIR" 2>/dev/null)" ]; then
  echo "make_security_keys: $DIR exists and is not empty; refusing to overwrite a keystore" >&2
  exit 2
fi
command -v openssl >/dev/null || { echo "make_security_keys: openssl is not installed (apt-get install openssl)" >&2; exit 1; }

mkdir -p "$DIR/public" "$DIR/private" "$DIR/enclaves"
DIR=$(cd "$DIR" && pwd)
umask 077  # keys readable by their owner only

# Dates of the certificates and grants: valid from yesterday for ten years (SROS2's span).
NOT_BEFORE=$(date -u -d 'yesterday' +%Y-%m-%dT%H:%M:%S)
NOT_AFTER=$(date -u -d '+3650 days' +%Y-%m-%dT%H:%M:%S)
DOMAINS='<domains><id_range><min>0</min><max>232</max></id_range></domains>'

# --- the CA: one EC P-256 key for identities and permissions, as SROS2 makes it --------
openssl ecparam -name prime256v1 -genkey -noout -out "$DIR/private/ca.key.pem" 2>/dev/null
openssl req -x509 -new -sha256 -days 3650 -key "$DIR/private/ca.key.pem" \
  -subj "/CN=footfall_keystore_ca" -out "$DIR/public/ca.cert.pem"
for kind in identity_ca permissions_ca; do
  ln -s ca.cert.pem "$DIR/public/$kind.cert.pem"
  ln -s ca.key.pem "$DIR/private/$kind.key.pem"
done

# Signs $1 (XML) into $2 as S/MIME (text, detached), the form Fast DDS reads.
sign() {
  openssl smime -sign -text -in "$1" -out "$2" \
    -signer "$DIR/public/permissions_ca.cert.pem" -inkey "$DIR/private/permissions_ca.key.pem"
}

# --- governance: one rule set for every domain ---------------------------------------
cat >"$DIR/enclaves/governance.xml" <<EOF
<?xml version="1.0" encoding="UTF-8"?>
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_governance.xsd">
  <domain_access_rules>
    <domain_rule>
      $DOMAINS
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
sign "$DIR/enclaves/governance.xml" "$DIR/enclaves/governance.p7s"

# Topic lists as <topic> elements ("rt" + the ROS name, ROS 2's mapping).
topics() { local t; for t in "$@"; do printf '<topic>rt%s</topic>' "$t"; done; }

# Both hosts publish their components' /diagnostics and read /clock (a simulated-time
# context follows /clock; the motion host drops its own samples).
VISION_PUBLISH=(/camera/depth/image_raw /camera/depth/camera_info /vio/pose /vio/camera_pose
                /terrain/map /terrain/points /planning/footsteps /diagnostics)
VISION_SUBSCRIBE=(/sim/world /clock /planning/request /camera/depth/image_raw /camera/depth/camera_info
                  /vio/pose /vio/camera_pose /terrain/map)
MOTION_PUBLISH=(/robot/state /sim/world /clock /goal_pose /robot/command /planning/request
                /controller/status /diagnostics)
# The motion host also reads what `footfall scenario --two-host`'s observer watches in its
# process (the requests, the world state and the vision host's map).
MOTION_SUBSCRIBE=(/planning/footsteps /controller/walk /robot/state /robot/command /controller/status
                  /goal_pose /clock /planning/request /sim/world /terrain/map)
OPERATOR_PUBLISH=(/controller/walk)

# enclave NAME PUBLISH_XML SUBSCRIBE_XML: key, certificate and signed permissions.
enclave() {
  local name=$1 publish=$2 subscribe=$3 d="$DIR/enclaves/$1"
  mkdir -p "$d"
  openssl ecparam -name prime256v1 -genkey -noout -out "$d/key.pem" 2>/dev/null
  openssl req -new -sha256 -key "$d/key.pem" -subj "/CN=\\/$name" -out "$d/req.csr"
  openssl x509 -req -sha256 -days 3650 -in "$d/req.csr" -CA "$DIR/public/identity_ca.cert.pem" \
    -CAkey "$DIR/private/identity_ca.key.pem" -set_serial "0x$(openssl rand -hex 8)" -out "$d/cert.pem" 2>/dev/null
  rm "$d/req.csr"
  ln -s ../../public/identity_ca.cert.pem "$d/identity_ca.cert.pem"
  ln -s ../../public/permissions_ca.cert.pem "$d/permissions_ca.cert.pem"
  ln -s ../governance.p7s "$d/governance.p7s"
  local pub_rule="" sub_rule=""
  [ -n "$publish" ] && pub_rule="<publish><topics>$publish</topics></publish>"
  [ -n "$subscribe" ] && sub_rule="<subscribe><topics>$subscribe</topics></subscribe>"
  cat >"$d/permissions.xml" <<EOF
<?xml version="1.0" encoding="UTF-8"?>
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_permissions.xsd">
  <permissions>
    <grant name="/$name">
      <subject_name>CN=/$name</subject_name>
      <validity><not_before>$NOT_BEFORE</not_before><not_after>$NOT_AFTER</not_after></validity>
      <allow_rule>
        $DOMAINS
        $pub_rule
        $sub_rule
      </allow_rule>
      <default>DENY</default>
    </grant>
  </permissions>
</dds>
EOF
  sign "$d/permissions.xml" "$d/permissions.p7s"
}

enclave vision_host "$(topics "${VISION_PUBLISH[@]}")" "$(topics "${VISION_SUBSCRIBE[@]}")"
enclave motion_host "$(topics "${MOTION_PUBLISH[@]}")" "$(topics "${MOTION_SUBSCRIBE[@]}")"
enclave operator "$(topics "${OPERATOR_PUBLISH[@]}")" "<topic>rt/*</topic>"

echo "make_security_keys: keystore in $DIR (enclaves: vision_host, motion_host, operator)"
