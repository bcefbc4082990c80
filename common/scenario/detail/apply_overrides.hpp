// SPDX-License-Identifier: MIT
// `--set key.path=value` and `--tier NAME` (a named set of such overrides in the file's
// `tiers:` section), applied to the parsed tree before it is read, so that an override is
// validated exactly as the file is. An issue in what an override wrote names the override.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "scenario/detail/yaml_reader.hpp"

namespace flightsim::scenario::detail {

struct Override {
  std::string key;    // dotted path; a sequence element by its index: mission.phases.1.altitude_m
  std::string value;  // YAML text: 2, true, [0, 1, 0], {kp: 1, kd: 0}, name; empty: remove the key
  std::string origin; // for issues: "--set solver.ranks=4" or "tier resolved: solver.ranks"
};

// Splits `key=value`; an issue (file "--set") when there is no '=' or no key.
[[nodiscard]] std::optional<Override> parse_set(const std::string& text, Diagnostics& diagnostics);

// The overrides of `tiers.<tier>` in `root`, then removes `tiers` from it (what follows the
// loader sees one tier). An unknown tier is an issue listing the file's tiers.
[[nodiscard]] std::vector<Override> tier_overrides(YAML::Node& root, const std::string& tier,
                                                   const SourceFile& source);

// Writes each override into `root`, creating mappings on the way; a path through a scalar or
// past a sequence's end is an issue. Each override's topmost written path is noted in the
// diagnostics, so that later issues at or below it name the override instead of a line.
void apply_overrides(YAML::Node& root, const std::vector<Override>& overrides, Diagnostics& diagnostics);

}  // namespace flightsim::scenario::detail
