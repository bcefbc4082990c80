// SPDX-License-Identifier: MIT
#pragma once
// airframe_loads.csv of a flight on the Euler solver (rank 0): per step the air's load on each
// part of the airframe (each wall patch that is not a rotor's: wall_body_wing is "wing"), force
// and moment about the CG in body axes from the gauge pressure p - p_inf (a part is an open
// surface: the free stream's pressure sums to zero only over the closed airframe), summed over
// the ranks, in SI with 17 significant digits. With rotor_loads.csv's rotor forces they make the
// aircraft's whole force: a wing's download, the fuselage's drag, what pushes it off its hover.
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace flightsim::solver {

// The column prefix of a wall patch: wall_body_<part> -> <part>, wall_body -> airframe, any
// other name as it is.
[[nodiscard]] std::string airframe_part_name(std::string_view patch);

class AirframeLoadsCsv {
 public:
  // append: go on with a file cut back to a checkpoint (util/step_csv.hpp), header and all.
  enum class Mode { create, append };
  AirframeLoadsCsv(const std::filesystem::path& file, const std::vector<std::string>& parts, Mode mode = Mode::create);
  void flush() { out_.flush(); }
  // loads: per part fx, fy, fz (N), mx, my, mz (N m), body axes, in the header's order.
  void write(std::int64_t step, double time_s, std::span<const double> loads);

 private:
  std::ofstream out_;
};

}  // namespace flightsim::solver
