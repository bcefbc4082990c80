// SPDX-License-Identifier: MIT
// `flightsim run`: validates the scenario, makes the run folder, starts the MPI job and
// every service as its own process, shows progress, and stops them all on Ctrl-C or on
// the first failure, saying which process failed and why.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

#include "scenario/load_scenario.hpp"

namespace flightsim::launcher {

struct RunOptions {
  std::filesystem::path scenario;
  std::optional<int> ranks;          // overrides solver.ranks
  std::filesystem::path out_dir;     // default runs/<run-id>
  std::string run_id;                // default: UTC time and pid
  std::optional<int> domain_id;      // overrides bus.domain_id
  bool quiet = false;                // no progress line
  bool no_record = false;            // no recording.mcap even if output.record is true
  bool oversubscribe = false;        // allow more solver ranks than this machine has cores
  scenario::LoadOptions load{};      // --tier, --set
};

// Why `ranks` solver ranks cannot run here (more than this machine's cores, unless
// oversubscribed), or an empty string.
[[nodiscard]] std::string rank_count_issue(int ranks, bool oversubscribe);

// Exit status: 0 completed, 1 a process failed, 2 bad input, 130 interrupted.
int run_command(const RunOptions& options);

}  // namespace flightsim::launcher
