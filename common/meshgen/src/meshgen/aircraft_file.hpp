// SPDX-License-Identifier: MIT
#pragma once
// An aircraft from an aircraft file (configs/aircraft/*.yaml) or from a scenario file naming
// one, through the scenario loader (the only code that reads YAML).
#include <scenario/scenario.hpp>

#include <filesystem>

namespace flightsim::meshgen {

// Throws scenario::ScenarioError with every issue of the aircraft file.
[[nodiscard]] scenario::Aircraft load_aircraft_file(const std::filesystem::path& file);

}  // namespace flightsim::meshgen
