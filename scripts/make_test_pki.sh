#!/bin/sh
# SPDX-License-Identifier: MIT
# A test PKI for DDS Security on a flightsim run (issue 21): an identity CA (ECDSA P-256), one
# certificate and key per participant name, governance (discovery, liveliness and every topic
# encrypted, only authenticated participants join) and permissions (each name may publish and
# subscribe every topic of every domain), both signed by the CA (S/MIME, as DDS Security asks).
#   scripts/make_test_pki.sh FOLDER NAME...
# e.g. NAMEs flightsim recorder dynamics_svc control_svc viewer_svc solver_rank_0 solver_rank_1.
# The folder is what a scenario's bus.security names. For tests and trials: a real deployment
# keeps the CA's key elsewhere.
set -eu
[ $# -ge 2 ] || { echo "usage: $0 FOLDER NAME..." >&2; exit 2; }
dir=$1
shift
mkdir -p "$dir/identities"
cd "$dir"
openssl ecparam -name prime256v1 -genkey -noout -out ca.key.pem 2>/dev/null
openssl req -x509 -new -key ca.key.pem -sha256 -days 3650 -subj "/O=flightsim/CN=flightsim test CA" -out ca.pem
now=$(date -u +%Y-%m-%dT%H:%M:%S)
grants=""
for name in "$@"; do
  openssl ecparam -name prime256v1 -genkey -noout -out "identities/$name.key.pem" 2>/dev/null
  openssl req -new -key "identities/$name.key.pem" -subj "/O=flightsim/CN=$name" -out "identities/$name.csr" 2>/dev/null
  openssl x509 -req -in "identities/$name.csr" -CA ca.pem -CAkey ca.key.pem -CAcreateserial -sha256 -days 3650 \
    -out "identities/$name.pem" 2>/dev/null
  rm "identities/$name.csr"
  grants="$grants
    <grant name=\"$name\">
      <subject_name>CN=$name, O=flightsim</subject_name>
      <validity><not_before>$now</not_before><not_after>2036-01-01T00:00:00</not_after></validity>
      <allow_rule>
        <domains><id_range><min>0</min><max>232</max></id_range></domains>
        <publish><topics><topic>*</topic></topics><partitions><partition>*</partition></partitions></publish>
        <subscribe><topics><topic>*</topic></topics><partitions><partition>*</partition></partitions></subscribe>
      </allow_rule>
      <default>DENY</default>
    </grant>"
done
cat > governance.xml <<XML
<?xml version="1.0" encoding="UTF-8"?>
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_governance.xsd">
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
cat > permissions.xml <<XML
<?xml version="1.0" encoding="UTF-8"?>
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_permissions.xsd">
  <permissions>$grants
  </permissions>
</dds>
XML
for doc in governance permissions; do
  openssl smime -sign -in "$doc.xml" -text -out "$doc.smime" -signer ca.pem -inkey ca.key.pem
done
echo "$dir: CA, governance, permissions and identities for: $*"
