// SPDX-License-Identifier: MIT
#include "preflight.hpp"

#include <cstdio>
#include <fstream>

#include "shell_command.hpp"

namespace flightsim::launcher {

std::string unreachable_host(const HostsPlan& plan, bool oversubscribe) {
  for (const Host& h : plan.remote_hosts_in_use()) {
    const auto [text, status] = shell_output("timeout 15 " + plan.agent_command(h, "nproc") + " 2>&1 < /dev/null");
    const std::string said = text.substr(0, text.find_last_not_of("\n") + 1);
    int cores = 0;
    if (status != 0 || std::sscanf(said.c_str(), "%d", &cores) != 1)
      return plan.file.string() + ": host " + h.name + " (" + h.address + ") cannot be reached through '" + plan.agent +
             "': " + (status == 124 ? std::string("no answer within 15 s") : "exit " + std::to_string(status)) +
             (said.empty() ? std::string{} : ": " + said);
    if (!oversubscribe && h.ranks > cores)
      return plan.file.string() + ": host " + h.name + " (" + h.address + "): expected at most its " +
             std::to_string(cores) + " cores of ranks, found " + std::to_string(h.ranks) + " (or --oversubscribe)";
  }
  return {};
}

std::string missing_identity(const std::filesystem::path& security, const std::vector<std::string>& names) {
  for (const std::string& name : names) {
    for (const char* suffix : {".pem", ".key.pem"}) {
      const std::filesystem::path file = security / "identities" / (name + suffix);
      if (!std::ifstream(file))
        return "bus.security: no readable " + file.string() + " (the DDS Security identity of " + name + ")";
    }
  }
  return {};
}

}  // namespace flightsim::launcher
