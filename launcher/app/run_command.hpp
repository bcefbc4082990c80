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
  std::optional<int> restarts{};     // overrides run.restarts
  std::filesystem::path hosts{};      // --hosts: where the processes go (hosts_file.hpp); empty: all here
};

struct ResumeOptions {
  std::filesystem::path run_dir;
  std::optional<int> restarts;       // overrides run.restarts
  bool quiet = false;
  bool oversubscribe = false;
};

// Why `ranks` solver ranks cannot run here (more than this machine's cores, unless
// oversubscribed), or an empty string.
[[nodiscard]] std::string rank_count_issue(int ranks, bool oversubscribe);

// Exit status: 0 completed, 1 a process failed, 2 bad input, 130 interrupted (after Ctrl-C or
// SIGTERM the run stops at its next step with a checkpoint, unless a second signal comes).
// With restarts (run.restarts, --restarts) a run whose process died goes on by itself from
// its newest complete checkpoint (summary.json lists each restart).
int run_command(const RunOptions& options);

// `flightsim resume RUN_DIR`: goes on from the run folder's newest complete checkpoint with the
// scenario.yaml it holds; the finished trajectory.csv, control.csv, rotor_loads.csv,
// airframe_loads.csv and recording are those of an uninterrupted run. Exit 2, changing nothing, when there is no
// usable checkpoint (none, damaged, or of another scenario or rank count).
int resume_command(const ResumeOptions& options);

}  // namespace flightsim::launcher
