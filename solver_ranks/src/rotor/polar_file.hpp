// SPDX-License-Identifier: MIT
#pragma once
// Airfoil polar tables from CSV files: comment lines start with '#', then the header
// "alpha_deg,cl,cd", then rows with alpha strictly increasing from -180 to 180.
#include "rotor/airfoil_polar.hpp"

#include <filesystem>
#include <stdexcept>
#include <vector>

namespace flightsim::solver {

// what() names the file, the line and what was expected and found.
class PolarError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

[[nodiscard]] AirfoilPolar read_polar_csv(const std::filesystem::path& file);

// The table for an aircraft file's `airfoil` entry: a path ending in .csv (relative to the
// aircraft file), else <name>.csv in the airfoils/ folder beside the aircraft file's folder,
// then in each of `more_dirs`. Throws PolarError listing the places it looked.
[[nodiscard]] std::filesystem::path find_polar_file(const std::string& airfoil, const std::filesystem::path& aircraft_file,
                                                    const std::vector<std::filesystem::path>& more_dirs);

}  // namespace flightsim::solver
