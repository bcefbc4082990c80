// SPDX-License-Identifier: MIT
#pragma once
// Checks made before any process starts anywhere (issue 21's bad input; exit 2): every other
// host of a hosts file answers through its agent and has the cores its ranks ask for, and every
// participant of a secured run finds its certificate and key, and the Foxglove bridge's port is free.
#include <filesystem>
#include <string>
#include <vector>

#include "hosts_file.hpp"

namespace flightsim::launcher {

// "" when every host that runs something answers `nproc` through the agent within 15 s and
// has at least as many cores as ranks (unless oversubscribe); else what went wrong, naming it.
[[nodiscard]] std::string unreachable_host(const HostsPlan& plan, bool oversubscribe);

// "" when <security>/identities/<name>.pem and .key.pem are readable for every name; else the
// first missing or unreadable file.
[[nodiscard]] std::string missing_identity(const std::filesystem::path& security, const std::vector<std::string>& names);

// "" when `port` is 0 (no bridge) or a TCP socket can listen on it on 127.0.0.1; else why not.
[[nodiscard]] std::string port_in_use(int port);

}  // namespace flightsim::launcher
