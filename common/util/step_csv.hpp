// SPDX-License-Identifier: MIT
#pragma once
// The per-step CSV files of a run (trajectory.csv, control.csv, rotor_loads.csv,
// airframe_loads.csv) on a resume: cut back to the rows a checkpoint covers, so that the
// resumed flight appends the rest and the finished file is byte-identical to an uninterrupted
// run's. A row's first field is its step.
#include <cstdint>
#include <filesystem>
#include <ostream>

namespace flightsim::util {

// Keeps the header and the rows whose step is below `first_step_to_drop`, rewriting the file in
// place (a temporary file renamed over it). Throws std::runtime_error, naming the file and line,
// when the file is missing, a row's step is not a whole number, or a step below the cut is
// missing (the file does not reach the checkpoint).
void cut_step_csv(const std::filesystem::path& file, std::int64_t first_step_to_drop);

// Writes ",<v>" with 17 significant digits (a double round-trips exactly): one field of a row.
void put_csv_field(std::ostream& out, double v);

}  // namespace flightsim::util
