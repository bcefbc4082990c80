// SPDX-License-Identifier: MIT
// The only code that sees scenario YAML (STYLE §3.6). The file format is documented by the
// commented examples in configs/; every value is converted to SI units and radians here.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "scenario/scenario.hpp"
#include "scenario/scenario_error.hpp"
#include "scenario/to_resolved_yaml.hpp"

namespace flightsim::scenario {

// What a user may change on the command line without editing the file.
struct LoadOptions {
  std::string tier{};             // a tier of the file's `tiers:` section; empty: the file as written
  std::vector<std::string> sets{};  // `key.path=value`, applied after the tier, validated as the file is
};

// Reads `file` and the aircraft file its `aircraft:` key names (relative to `file`), or an
// inline aircraft mapping. Throws ScenarioError holding every issue found in both files.
[[nodiscard]] Scenario load_scenario(const std::filesystem::path& file, const LoadOptions& options = {});

// As load_scenario, but prints the issues to stderr and exits with code 2 (STYLE §3.5:
// config errors end the process before any MPI or DDS work).
[[nodiscard]] Scenario load_scenario_or_exit(const std::filesystem::path& file, const LoadOptions& options = {});

}  // namespace flightsim::scenario
