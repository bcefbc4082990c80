// SPDX-License-Identifier: MIT
// What the supervisor is told to start, and what it reports when a process ends.
#pragma once

#include <sys/types.h>

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace flightsim::launcher {

struct ProcessSpec {
  std::string name;                  // e.g. "dynamics_svc", "solver_ranks"
  std::vector<std::string> argv;     // argv[0]: a path (contains '/') or a name looked up on PATH
  std::filesystem::path log_file;    // stdout+stderr of the child (created/truncated, parents
                                     // created); empty: the child shares the launcher's
  std::vector<std::pair<std::string, std::string>> env;  // added to / overriding the environment
  bool essential = true;             // its failure stops the run (false: reported, the run goes on)
  std::string host{};                // where it runs when the run spans hosts ("" here), for messages
  // Started through a relay that reports its child's death by signal s as exit code 128 + s
  // (mpirun placing one process on another host): the exit then reads as that signal.
  bool relays_signals = false;
};

struct ProcessExit {
  std::string name;
  std::string host;                         // ProcessSpec::host
  pid_t pid = 0;
  int exit_code = -1;                       // -1 when killed by a signal
  int signal = 0;                           // 0 when it exited normally
  bool stopped_by_us = false;               // we sent it SIGTERM/SIGKILL during stop_all
  double cpu_s = 0.0;                       // user + system CPU time, with the children it waited
                                            // for (mpirun: its ranks)
  std::vector<std::string> last_log_lines;  // last 20 lines of its log
  std::filesystem::path log_file;           // where the whole log is (empty if none)
};

// Number of log lines kept in ProcessExit::last_log_lines.
inline constexpr std::size_t exit_log_lines = 20;

// One paragraph for a user: "dynamics_svc (pid 123) was killed by signal 9 (Killed)\n
//   last log lines:\n    ..." — names the process, the cause and what it last said.
[[nodiscard]] std::string describe(const ProcessExit& exit);

}  // namespace flightsim::launcher
