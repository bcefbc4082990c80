// SPDX-License-Identifier: MIT
// The launcher's watch over one run folder (DESIGN §1; issue 22): each attempt starts the
// recorder and every process (from a checkpoint when resumed), shows progress, stops the run at
// a checkpoint on Ctrl-C or SIGTERM, and on a process's death restarts the run from its newest
// complete checkpoint while restarts are left; at the end the video and summary.json.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

#include "hosts_file.hpp"
#include "run_folder.hpp"
#include "scenario/scenario.hpp"
#include "stop_signals.hpp"

namespace flightsim::launcher {

// One run folder being flown (a new run, or one resumed), and how.
struct Flight {
  scenario::Scenario s;
  std::string run_id;
  std::filesystem::path out;
  bool record = false;
  bool quiet = false;
  int restarts = 0;  // automatic restarts left after a process dies
  std::optional<HostsPlan> hosts;  // where the processes go when the run spans hosts (--hosts)
};

// Flies the run folder from `resume_at` (-1: the start), restarting from its newest complete
// checkpoint after a process dies while f.restarts are left; then the video and summary.json
// (from `summary`, which names the run). Returns the exit status (run_command.hpp).
int supervise(Flight& f, std::int64_t resume_at, RunSummary summary, StopSignals& stop);

// "flightsim: <text>" on stderr: what the launcher says.
void say(const std::string& text);

}  // namespace flightsim::launcher
