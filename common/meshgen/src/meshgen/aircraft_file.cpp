// SPDX-License-Identifier: MIT
#include "meshgen/aircraft_file.hpp"

#include <scenario/load_scenario.hpp>

#include <unistd.h>

#include <fstream>

namespace flightsim::meshgen {

scenario::Aircraft load_aircraft_file(const std::filesystem::path& file) {
  try {
    return scenario::load_scenario(file).aircraft;  // a scenario file
  } catch (const scenario::ScenarioError&) {
  }
  // An aircraft file: the loader reads aircraft files only through a scenario, so wrap it in
  // a minimal one (its issues then name the aircraft file and its lines).
  const std::filesystem::path abs = std::filesystem::absolute(file);
  std::string quoted;
  for (const char c : abs.string()) {
    if (c == '"' || c == '\\') quoted.push_back('\\');
    quoted.push_back(c);
  }
  const std::filesystem::path wrapper =
      std::filesystem::temp_directory_path() / ("flightsim_mesh_" + std::to_string(::getpid()) + ".yaml");
  {
    std::ofstream out(wrapper);
    out << "name: mesh\naircraft: \"" << quoted << "\"\ntime: {dt_s: 1.0, steps: 1}\n";
  }
  try {
    scenario::Aircraft a = scenario::load_scenario(wrapper).aircraft;
    std::filesystem::remove(wrapper);
    return a;
  } catch (...) {
    std::filesystem::remove(wrapper);
    throw;
  }
}

}  // namespace flightsim::meshgen
