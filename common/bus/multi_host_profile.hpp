// SPDX-License-Identifier: MIT
#pragma once
// The DDS profile of a run over several hosts (issue 21): the embedded profile
// (flightsim_dds_profile.xml) with UDP on the hosts' addresses instead of loopback, every host
// an initial peer (unicast discovery: no multicast needed on the hosts' network), and no shared
// memory (it does not cross hosts, nor network namespaces). One file serves every host: each
// process uses those of the addresses that are its own. Processes load it through
// FLIGHTSIM_DDS_PROFILE.
#include <stdexcept>
#include <string>
#include <vector>

namespace flightsim::bus {

// Throws std::logic_error when the embedded profile lacks a part this rewrites (a test keeps
// the two in step).
// discovery_server: the address of a Fast DDS discovery server (`fastdds discovery -i 0`, port
// 11811) for discovery instead of every host a peer of every other (many hosts); "": none.
[[nodiscard]] std::string multi_host_profile(const std::vector<std::string>& addresses,
                                             const std::string& discovery_server = {});

// The port and GUID prefix of `fastdds discovery -i 0`.
inline constexpr int discovery_server_port = 11811;
inline constexpr const char* discovery_server_prefix = "44.53.00.5f.45.50.52.4f.53.49.4d.41";

}  // namespace flightsim::bus
