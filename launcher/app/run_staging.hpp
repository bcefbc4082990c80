// SPDX-License-Identifier: MIT
#pragma once
// Runs over hosts without a shared file system (hosts file `file_system: separate`, issue 21):
// every host has the run folder at the launcher's path on a disk of its own. Before the
// processes start, the launcher copies the run's inputs there; after they end (and before a
// rejoin reads a service's rejoin point), it brings what each host wrote back into the one run
// folder. The copies go by rsync over the hosts file's agent, the way mpirun reaches the hosts,
// so only what changed travels (a mesh is sent once, not at every restart).
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "hosts_file.hpp"

namespace flightsim::launcher {

// A copy to or from a host failed: names the host, the direction and rsync's words.
class StagingError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Before an attempt, to every other host that runs something: the run folder without the
// outputs that are not read back (logs, flow files, recording, video, plots), so scenario.yaml,
// dds_profile.xml, hosts.yaml, the CSV files and checkpoints a resume goes on from, and a
// recording a resumed recorder carries; `inputs` (the mesh file, the bus.security folder) at
// their own paths. An earlier attempt's logs there are removed first (they were gathered).
void stage_inputs(const HostsPlan& plan, const std::filesystem::path& out,
                  const std::vector<std::filesystem::path>& inputs);

// After an attempt: every file the other hosts in use wrote into their run folder comes into
// `out`, where it is newer there (what this host wrote itself, or copied out, stays).
// `only_host` limits it to one host (a rejoin's). Returns "" or what failed, naming the host:
// a host that went down must not stop the others' outputs from coming back.
[[nodiscard]] std::string gather_outputs(const HostsPlan& plan, const std::filesystem::path& out,
                                         const std::string& only_host = {});

// `file_system: shared`: "" when every other host in use reads the token this launcher wrote
// into the run folder; else which host does not see it (no shared file system there).
[[nodiscard]] std::string unshared_run_folder(const HostsPlan& plan, const std::filesystem::path& out);

// `file_system: separate`: "" when rsync runs here and on every other host in use; else where not.
[[nodiscard]] std::string missing_rsync(const HostsPlan& plan);

}  // namespace flightsim::launcher
