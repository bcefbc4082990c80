// SPDX-License-Identifier: MIT
// The run folder: one place per run for the scenario as run, one log per process, the
// outputs, and summary.json (DESIGN §6). Never overwrites an earlier run.
#pragma once

#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace flightsim::launcher {

// Creates `dir` (and parents). Refuses (std::runtime_error naming it) when it exists and is
// not empty, so that nothing of an earlier run is lost.
void create_run_folder(const std::filesystem::path& dir);
// The same refusal without creating anything: checked before the slow steps (meshing).
void check_run_folder_free(const std::filesystem::path& dir);

struct RunSummary {
  std::string scenario;
  std::string run_id;
  std::string outcome;             // "completed" or "failed: <cause>"
  long long steps = 0;             // steps completed
  double sim_s = 0.0;
  double wall_s = 0.0;
  int ranks = 0;
  std::map<std::string, std::vector<std::string>> files;  // by kind, paths relative to the folder
  std::map<std::string, double> cpu_s;  // by process (solver_ranks: mpirun and its ranks)
  long long resumed_from = -1;     // `flightsim resume`: the checkpoint's step (-1: not resumed)
  struct Restart {
    long long failed_at_step = 0;
    std::string cause;
    long long resumed_from = -1;   // the checkpoint's step (a rejoin: its rejoin point's); -1: from the beginning
    std::string restarted = "every process";  // or the one service that rejoined the running run
  };
  std::vector<Restart> restarts;   // --restarts: each automatic restart after a process died
};

// The run id summary.json names ("" when it has none): a resumed run keeps its partition.
[[nodiscard]] std::string summary_run_id(const std::filesystem::path& dir);

// Lists what the folder holds (logs, trajectory, recording, video, ...) by kind.
[[nodiscard]] std::map<std::string, std::vector<std::string>> list_outputs(const std::filesystem::path& dir);

// Moves the logs of an earlier attempt of this run (a restart, `flightsim resume`) out of the
// way before the processes start again and truncate theirs: every file directly in
// <dir>/logs/ except carried recordings goes to <dir>/logs/attempt_<n>/, n the first free
// number. Returns that folder, or an empty path when there was nothing to keep.
std::filesystem::path keep_earlier_logs(const std::filesystem::path& dir);

// Writes summary.json atomically (temporary file + rename).
void write_summary(const std::filesystem::path& dir, const RunSummary& summary);

}  // namespace flightsim::launcher
