// SPDX-License-Identifier: MIT
// `flightsim study`: which cases a study has (configs/studies/<id>_*.yaml), which of them a
// run folder already holds complete, and the ETA across cases. No processes, no DDS.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace flightsim::launcher {

// The studies of ../shared/reference: 000 (tiltrotor descent), 001 (octorotor rotor stop),
// 003 (octorotor forward flight and turns in wind).
[[nodiscard]] const std::vector<std::string>& study_names();

struct StudyCase {
  std::string name;              // the file's stem, also its run folder's name
  std::filesystem::path file;
};

// The study's files in `studies_dir`, in name order, whose stem matches `glob` (fnmatch;
// empty matches all). Throws std::invalid_argument naming the study or the pattern (with the
// study's cases) when nothing is found.
[[nodiscard]] std::vector<StudyCase> study_cases(const std::filesystem::path& studies_dir, const std::string& study,
                                                 const std::string& glob);

struct CaseRecord {
  // "completed" when `case_dir/summary.json` says so; otherwise "failed: ..." as written there,
  // "incomplete" (a folder without a summary: the run was cut off) or "not_run" (no folder).
  std::string outcome;
  double wall_s = 0.0;  // as summary.json has it (0 without one)
};
[[nodiscard]] CaseRecord read_case(const std::filesystem::path& case_dir);

// Wall seconds left, from the wall time per simulated second of the cases flown so far;
// nullopt before any case has finished.
[[nodiscard]] std::optional<double> study_eta_s(double wall_s_done, double sim_s_done, double sim_s_left);

}  // namespace flightsim::launcher
