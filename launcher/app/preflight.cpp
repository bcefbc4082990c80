// SPDX-License-Identifier: MIT
#include "preflight.hpp"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstring>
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

std::string port_in_use(int port) {
  if (port <= 0) return {};
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  if (fd < 0) return std::string("cannot make a socket: ") + std::strerror(errno);
  const int on = 1;
  ::setsockopt(fd, SOL_SOCKET, SO_REUSEADDR, &on, sizeof on);  // as the bridge will
  sockaddr_in at{};
  at.sin_family = AF_INET;
  at.sin_port = htons(static_cast<std::uint16_t>(port));
  at.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  const bool ok = ::bind(fd, reinterpret_cast<const sockaddr*>(&at), sizeof at) == 0 && ::listen(fd, 1) == 0;
  const int err = errno;
  ::close(fd);
  return ok ? std::string() : "port " + std::to_string(port) + " on 127.0.0.1 is in use (" + std::strerror(err) + ")";
}

}  // namespace flightsim::launcher
