// SPDX-License-Identifier: MIT
#include "flight/rotor_loads_csv.hpp"

#include "util/step_csv.hpp"

#include <limits>
#include <numbers>
#include <stdexcept>

namespace flightsim::solver {

RotorLoadsCsv::RotorLoadsCsv(const std::filesystem::path& file, const std::vector<std::string>& rotors, bool with_inflow,
                             Mode mode)
    : out_(file, mode == Mode::append ? std::ios::app : std::ios::trunc), with_inflow_(with_inflow) {
  if (!out_) throw std::runtime_error("cannot write " + file.string());
  if (mode == Mode::append) return;
  out_ << "step,time_s";
  for (const std::string& r : rotors)
    out_ << ',' << r << "_angle_deg," << r << "_tilt_deg," << r << "_thrust_n," << r << "_torque_nm," << r << "_fx_body_n," << r
         << "_fy_body_n," << r << "_fz_body_n," << r << "_inflow_m_s";
  out_ << '\n';
}

void RotorLoadsCsv::write(std::int64_t step, double time_s, std::span<const double> angle_rad,
                          std::span<const double> tilt_rad, std::span<const RotorLoad> loads,
                          const ReferenceScales& scales) {
  auto put = [&](double v) { util::put_csv_field(out_, v); };
  out_ << step;
  put(time_s);
  const double f = scales.force_n(), m = scales.moment_nm(), v = scales.speed_to_si(1.0);
  for (std::size_t i = 0; i < loads.size(); ++i) {
    put(i < angle_rad.size() ? angle_rad[i] * 180.0 / std::numbers::pi : 0.0);
    put(i < tilt_rad.size() ? tilt_rad[i] * 180.0 / std::numbers::pi : 0.0);
    put(loads[i].thrust * f), put(loads[i].torque * m);
    put(loads[i].force_body.x * f), put(loads[i].force_body.y * f), put(loads[i].force_body.z * f);
    put(with_inflow_ ? loads[i].mean_inflow * v : std::numeric_limits<double>::quiet_NaN());
  }
  out_ << '\n' << std::flush;
}

}  // namespace flightsim::solver
