// SPDX-License-Identifier: MIT
#include "preflight.hpp"

#include <sys/wait.h>

#include <cstdio>
#include <fstream>

namespace flightsim::launcher {
namespace {

std::string quoted(const std::string& s) {
  std::string out = "'";
  for (const char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

// The command's output and exit status (127: could not run it).
std::pair<std::string, int> output_of(const std::string& command) {
  std::string out;
  FILE* pipe = ::popen(command.c_str(), "r");
  if (pipe == nullptr) return {"", 127};
  char buffer[256];
  while (std::fgets(buffer, sizeof buffer, pipe) != nullptr) out += buffer;
  const int status = ::pclose(pipe);
  return {out, WIFEXITED(status) ? WEXITSTATUS(status) : 128};
}

}  // namespace

std::string unreachable_host(const HostsPlan& plan, bool oversubscribe) {
  for (const Host& h : plan.hosts) {
    bool used = h.ranks > 0;
    for (const auto& [service, host] : plan.service_host) used = used || host == h.name;
    if (!used || plan.is_local(h.name)) continue;
    const auto [text, status] =
        output_of("timeout 15 " + quoted(plan.agent) + " " + quoted(h.address) + " nproc 2>&1 < /dev/null");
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
