// SPDX-License-Identifier: MIT
#include "control_csv.hpp"

#include <cstdio>
#include <stdexcept>
#include <string>

#include "frames/euler_angles.hpp"

namespace flightsim::control {
namespace {

std::string number(double x) {
  char text[40];
  std::snprintf(text, sizeof text, "%.17g", x);
  return text;
}

}  // namespace

ControlCsv::ControlCsv(const std::filesystem::path& path, bool append)
    : out_(path, append ? std::ios::app : std::ios::trunc), header_written_(append) {
  if (!out_) throw std::runtime_error("cannot write " + path.string());
}

void ControlCsv::write(const VehicleState& s, const ControlOutput& c, const std::optional<MeasuredLoad>& load) {
  const std::int64_t step = s.step;
  const double time_s = s.time_s;
  if (!header_written_) {
    out_ << "step,time_s,phase_index,phase";
    for (const auto& t : c.targets) out_ << ",target." << t.name;
    for (const auto& e : c.errors) out_ << ",error." << e.name;
    for (const auto& m : c.manipulated) out_ << ',' << m.name;
    for (const auto& r : c.rotors) out_ << ',' << r.rotor << ".collective_rad," << r.rotor << ".cyclic_lon_rad";
    out_ << ",fx_n,fy_n,fz_n,mx_nm,my_nm,mz_nm,x_m,y_m,z_m,vx_m_s,vy_m_s,vz_m_s,roll_deg,pitch_deg,yaw_deg\n";
    header_written_ = true;
  }
  std::string line = std::to_string(step) + ',' + number(time_s) + ',' + std::to_string(c.phase_index) + ',' + c.phase;
  for (const auto& t : c.targets) line += ',' + number(t.value);
  for (const auto& e : c.errors) line += ',' + number(e.value);
  for (const auto& m : c.manipulated) line += ',' + number(m.value);
  for (const auto& r : c.rotors) line += ',' + number(r.collective_rad) + ',' + number(r.cyclic_longitudinal_rad);
  for (int k = 0; k < 3; ++k) line += ',' + number(load ? load->force_inertial_n[k] : not_applicable);
  for (int k = 0; k < 3; ++k) line += ',' + number(load ? load->moment_body_nm[k] : not_applicable);
  for (int k = 0; k < 3; ++k) line += ',' + number(s.position_m[k]);
  for (int k = 0; k < 3; ++k) line += ',' + number(s.velocity_m_s[k]);
  const frames::EulerAngles e = frames::euler_angles(s.attitude);
  constexpr double deg = 180.0 / 3.14159265358979323846;
  for (const double a : {e.roll_rad, e.pitch_rad, e.yaw_rad}) line += ',' + number(a * deg);
  out_ << line << '\n';
}

}  // namespace flightsim::control
