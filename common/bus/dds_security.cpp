// SPDX-License-Identifier: MIT
#include "bus/dds_security.hpp"

#include <cstdlib>

#include "bus/participant.hpp"

namespace flightsim::bus {

void apply_security(eprosima::fastdds::dds::DomainParticipantQos& qos, const std::string& who) {
  const char* folder = std::getenv("FLIGHTSIM_DDS_SECURITY");
  if (folder == nullptr || *folder == '\0') return;
  const char* identity = std::getenv("FLIGHTSIM_DDS_IDENTITY");
  const std::string name = identity != nullptr && *identity != '\0' ? identity : who;
  const std::filesystem::path dir(folder);
  const std::filesystem::path cert = dir / "identities" / (name + ".pem"), key = dir / "identities" / (name + ".key.pem");
  for (const auto& file : {dir / "ca.pem", dir / "governance.smime", dir / "permissions.smime", cert, key})
    if (!std::filesystem::exists(file))
      throw BusError("DDS Security (FLIGHTSIM_DDS_SECURITY=" + dir.string() + ") for " + name + ": no " + file.string());
  const auto url = [](const std::filesystem::path& p) { return "file://" + std::filesystem::absolute(p).string(); };
  auto& props = qos.properties().properties();
  props.emplace_back("dds.sec.auth.plugin", "builtin.PKI-DH");
  props.emplace_back("dds.sec.auth.builtin.PKI-DH.identity_ca", url(dir / "ca.pem"));
  props.emplace_back("dds.sec.auth.builtin.PKI-DH.identity_certificate", url(cert));
  props.emplace_back("dds.sec.auth.builtin.PKI-DH.private_key", url(key));
  props.emplace_back("dds.sec.access.plugin", "builtin.Access-Permissions");
  props.emplace_back("dds.sec.access.builtin.Access-Permissions.permissions_ca", url(dir / "ca.pem"));
  props.emplace_back("dds.sec.access.builtin.Access-Permissions.governance", url(dir / "governance.smime"));
  props.emplace_back("dds.sec.access.builtin.Access-Permissions.permissions", url(dir / "permissions.smime"));
  props.emplace_back("dds.sec.crypto.plugin", "builtin.AES-GCM-GMAC");
}

void use_security(const std::filesystem::path& folder) {
  if (folder.empty()) return;
  ::setenv("FLIGHTSIM_DDS_SECURITY", std::filesystem::absolute(folder).c_str(), 1);
}

}  // namespace flightsim::bus
