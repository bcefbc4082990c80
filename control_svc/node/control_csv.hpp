// SPDX-License-Identifier: MIT
// control.csv: one row per step of what the controller aimed at, saw and commanded, plus
// the measured load (Σ forces(n) over the ranks), and the state(n) it answered (position,
// velocity, Euler angles), for plots (flightsim_plot) and checks.
// Numbers with 17 significant digits (round-trip exact); "nan" where a channel does not apply.
#pragma once

#include <filesystem>
#include <fstream>
#include <optional>

#include <Eigen/Core>

#include "flight_controller.hpp"
#include "vehicle_state.hpp"

namespace flightsim::control {

struct MeasuredLoad {
  Eigen::Vector3d force_inertial_n = Eigen::Vector3d::Zero();
  Eigen::Vector3d moment_body_nm = Eigen::Vector3d::Zero();
};

class ControlCsv {
 public:
  // append: a resumed flight's, the file cut back to its checkpoint (the header is there).
  ControlCsv(const std::filesystem::path& path, bool append);
  void close() { out_.close(); }
  // To the OS: the rows before a checkpoint must outlive a crash of this process (resume cuts back to them).
  void flush() { out_.flush(); }
  // The header comes from the first row's channels (the same every step).
  void write(const VehicleState& s, const ControlOutput& out, const std::optional<MeasuredLoad>& load);

 private:
  std::ofstream out_;
  bool header_written_ = false;
};

}  // namespace flightsim::control
