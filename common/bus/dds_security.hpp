// SPDX-License-Identifier: MIT
#pragma once
// DDS Security on the run's bus (issue 21; the OMG DDS Security builtin plugins compiled into
// Debian's Fast DDS): authentication by the identity CA's certificates (PKI-DH), access control
// by signed governance and permissions, and AES-GCM encryption of discovery, liveliness and
// every topic. A process takes its folder from FLIGHTSIM_DDS_SECURITY (set from the scenario's
// bus.security by every flightsim process, or by hand for an outside tool) and its identity,
// identities/<name>.pem and <name>.key.pem, from FLIGHTSIM_DDS_IDENTITY (default: the
// participant's own name, e.g. dynamics_svc, solver_rank_1, recorder, flightsim).
#include <filesystem>
#include <string>

#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>

namespace flightsim::bus {

// Adds the security plugins' properties when FLIGHTSIM_DDS_SECURITY is set. Throws BusError
// naming the file when the identity's certificate or key is missing.
void apply_security(eprosima::fastdds::dds::DomainParticipantQos& qos, const std::string& who);

// This process's and its children's security folder (the scenario's bus.security; empty: off).
void use_security(const std::filesystem::path& folder);

}  // namespace flightsim::bus
