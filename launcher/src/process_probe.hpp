// SPDX-License-Identifier: MIT
// Read-only questions about processes, answered from /proc (Linux).
#pragma once

#include <sys/types.h>

#include <string>
#include <vector>

namespace flightsim::launcher {

// True if `pid` exists and is not a zombie (a zombie runs nothing; only its parent can
// reap it, and a container's PID 1 may never do so for orphans).
[[nodiscard]] bool process_alive(pid_t pid);

// Live (non-zombie) members of process group `pgid`.
[[nodiscard]] std::vector<pid_t> live_group_members(pid_t pgid);

// Live processes (not this one) whose command line holds `option` followed by `value` as two
// arguments, e.g. "--run-id" and a run's id: the run's processes wherever they went (MPI ranks
// left behind by a killed mpirun are in a process group of their own).
[[nodiscard]] std::vector<pid_t> live_processes_with_argument(const std::string& option, const std::string& value);

}  // namespace flightsim::launcher
