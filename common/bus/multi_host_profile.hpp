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
[[nodiscard]] std::string multi_host_profile(const std::vector<std::string>& addresses);

}  // namespace flightsim::bus
