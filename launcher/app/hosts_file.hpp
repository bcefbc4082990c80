// SPDX-License-Identifier: MIT
#pragma once
// Where a run's processes go when it spans several hosts (issue 21): `flightsim run --hosts FILE`.
//
//   launcher: a                   # the host this launcher runs on (its processes start directly)
//   network: 198.51.100.0/24      # the hosts' network: MPI's TCP and DDS use it
//   agent: ssh                    # how mpirun reaches the other hosts (plm_rsh_agent; default ssh)
//   discovery: unicast            # or server: Fast DDS's discovery server on the launcher's host
//                                 # (default: server for more than 8 hosts)
//   file_system: shared           # or separate: each host has its own disk (run_staging.hpp)
//   hosts:
//     - {name: a, address: 198.51.100.1, ranks: 1, services: [recorder, viewer_svc]}
//     - {name: b, address: 198.51.100.2, ranks: 1}
//     - {name: c, address: 198.51.100.3, services: [dynamics_svc, control_svc]}
//
// The ranks add up to the scenario's solver.ranks; a service not placed runs on the launcher's
// host. Every host has the run folder at the same path, where each process writes its outputs
// and logs: one folder on a shared file system, or, with `file_system: separate`, a folder of
// that path on each host, which the launcher fills with the run's inputs before the processes
// start and gathers back after (run_staging.hpp).
#include <filesystem>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace flightsim::launcher {

class HostsFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct Host {
  std::string name, address;
  int ranks = 0;
};

struct HostsPlan {
  std::filesystem::path file;
  std::string launcher_host;                  // a host's name
  std::string network;                        // CIDR, e.g. 198.51.100.0/24
  std::string agent = "ssh";
  bool discovery_server = false;              // `fastdds discovery` on the launcher's host
  bool discovery_given = false;               // the file says which (else: by the host count)
  bool shared_file_system = true;             // false: inputs staged to each host, outputs gathered
  std::vector<Host> hosts;                    // in the file's order: ranks are numbered across them
  std::map<std::string, std::string> service_host;  // dynamics_svc, control_svc, recorder, viewer_svc -> host name

  [[nodiscard]] const Host& host(const std::string& name) const;
  [[nodiscard]] bool is_local(const std::string& host_name) const { return host_name == launcher_host; }
  [[nodiscard]] std::vector<std::string> addresses() const;
  // The hosts other than the launcher's that run a rank or a service.
  [[nodiscard]] std::vector<Host> remote_hosts_in_use() const;
  // The /bin/sh line that runs `command` (a shell command) on `h` through the agent.
  [[nodiscard]] std::string agent_command(const Host& h, const std::string& command) const;
};

// The services a hosts file places.
inline const std::vector<std::string> placeable_services{"dynamics_svc", "control_svc", "recorder", "viewer_svc"};

// Reads and checks the file against the scenario's rank count. Throws HostsFileError naming the
// file, the place and what was expected and found (every issue, one per line).
[[nodiscard]] HostsPlan read_hosts_file(const std::filesystem::path& file, int solver_ranks);

}  // namespace flightsim::launcher
