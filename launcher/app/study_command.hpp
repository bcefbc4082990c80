// SPDX-License-Identifier: MIT
// `flightsim study 000|001|003|all`: flies a reference study's cases one after another
// (each a `flightsim run` of its own), then builds the study's report (studies/report/).
#pragma once

#include <filesystem>
#include <string>

#include "scenario/load_scenario.hpp"

namespace flightsim::launcher {

struct StudyOptions {
  std::string study;                 // 000, 001, 003 or all
  std::filesystem::path out_dir;     // the study folder (for all: one folder per study in it)
  std::string cases;                 // fnmatch pattern on the case names; empty: every case
  scenario::LoadOptions load;        // --tier and --set, applied to every case
  bool resume = false;               // keep the completed cases of an existing folder
  bool oversubscribe = false;
  bool quiet = false;
};

// Exit status: 0 every case completed and the report was written, 1 a case or the report
// failed (the report says which and why), 2 bad input (nothing run), 130 interrupted.
int study_command(const StudyOptions& options);

}  // namespace flightsim::launcher
