// SPDX-License-Identifier: MIT
#pragma once
// rotor_loads.csv of a flight on the Euler solver (rank 0): per step and rotor the angle it
// has turned (integrated from the commanded rpm), its nacelle's tilt (0 without one), thrust, shaft torque and force in body
// axes, summed over the ranks, in SI with 17 significant digits (the forces topic carries the
// same loads per rank). Resolved rotors and actuator disks alike; an actuator disk also gives
// the area-mean inflow through it (m/s against the axis; nan for resolved rotors, which do not
// sample it).
#include "numerics/nondim.hpp"
#include "rotor/actuator_disk.hpp"

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <span>
#include <string>
#include <vector>

namespace flightsim::solver {

class RotorLoadsCsv {
 public:
  // append: go on with a file cut back to a checkpoint (util/step_csv.hpp), header and all.
  enum class Mode { create, append };
  RotorLoadsCsv(const std::filesystem::path& file, const std::vector<std::string>& rotors, bool with_inflow,
                Mode mode = Mode::create);
  // To the OS: a checkpoint's rows must outlive a crash of this process (resume cuts back to them).
  void flush() { out_.flush(); }
  void write(std::int64_t step, double time_s, std::span<const double> angle_rad, std::span<const double> tilt_rad,
             std::span<const RotorLoad> loads, const ReferenceScales& scales);

 private:
  std::ofstream out_;
  bool with_inflow_;
};

}  // namespace flightsim::solver
