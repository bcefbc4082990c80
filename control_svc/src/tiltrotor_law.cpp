// SPDX-License-Identifier: MIT
#include "tiltrotor_law.hpp"

#include <algorithm>
#include <stdexcept>

#include "flight_angles.hpp"
#include "open_loop_law.hpp"

namespace flightsim::control {

TiltrotorLaw::TiltrotorLaw(const scenario::Aircraft& aircraft, const scenario::ControlConfig& control)
    : aircraft_(aircraft),
      control_(control),
      descent_(control.tiltrotor.descent_rate),
      altitude_(control.tiltrotor.altitude),
      roll_(control.tiltrotor.roll),
      pitch_(control.tiltrotor.pitch),
      yaw_(control.tiltrotor.yaw) {
  if (aircraft.rotors.empty()) throw std::invalid_argument("tiltrotor: the aircraft has no rotors");
  default_trim_.rpm = aircraft.rotors.front().hover_rpm;
  default_trim_.collective_rad = aircraft.rotors.front().collective_rad;
}

LawOutput TiltrotorLaw::step(const VehicleState& s, const Setpoint& sp, const TiltrotorTrim& trim, double dt_s) {
  const auto& cfg = control_.tiltrotor;
  if (sp.vertical != last_vertical_) {
    descent_.reset();
    altitude_.reset();
  }
  last_vertical_ = sp.vertical;
  const FlightAngles f = flight_angles(s);
  const Eigen::Vector3d& w = s.body_rates_rad_s;
  const double e_roll = angle_difference(sp.roll_rad, f.euler.roll_rad);
  const double e_pitch = angle_difference(sp.pitch_rad, f.euler.pitch_rad);
  const double e_yaw = angle_difference(sp.yaw_rad, f.euler.yaw_rad);
  double e_alt = not_applicable, e_climb = not_applicable;
  double collective = 0.0, roll = 0.0, pitch = 0.0, yaw = 0.0;
  if (!sp.captive) {
    // The collective's room about the trim: its integral must not wind up at a blade limit.
    const double lo = cfg.collective_min_rad - trim.collective_rad, hi = cfg.collective_max_rad - trim.collective_rad;
    if (sp.vertical == VerticalMode::altitude) {
      e_alt = sp.altitude_m - s.position_m.y();
      collective = altitude_.step_within(e_alt, s.velocity_m_s.y(), dt_s, lo, hi);
    } else {
      e_climb = sp.climb_rate_m_s - s.velocity_m_s.y();
      collective = descent_.step_within(e_climb, s.acceleration_m_s2.y(), dt_s, lo, hi);
    }
    roll = roll_.step(e_roll, w.x(), dt_s);
    pitch = pitch_.step_within(e_pitch, w.z(), dt_s, -cfg.cyclic_max_rad, cfg.cyclic_max_rad);  // the tilt's room
    yaw = yaw_.step(e_yaw, w.y() - sp.yaw_rate_rad_s, dt_s);
  }
  LawOutput out;
  const std::size_t n = aircraft_.rotors.size();
  out.rotors.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const auto& spec = aircraft_.rotors[i];
    const double side = spec.hub_m[2] < 0.0 ? -1.0 : (spec.hub_m[2] > 0.0 ? 1.0 : 0.0);
    RotorSetpoint& r = out.rotors[i];
    r.rotor = spec.name;
    r.stopped = i < sp.stopped.size() && sp.stopped[i];
    r.rpm = r.stopped ? 0.0 : limit_rpm(trim.rpm, control_);
    r.collective_rad =
        std::clamp(trim.collective_rad + collective - side * roll, cfg.collective_min_rad, cfg.collective_max_rad);
    const double forward_tilt = std::clamp(-pitch + side * yaw, -cfg.cyclic_max_rad, cfg.cyclic_max_rad);
    r.cyclic_longitudinal_rad = -forward_tilt;
  }
  const bool alt = sp.vertical == VerticalMode::altitude && !sp.captive;
  const bool climb = sp.vertical == VerticalMode::climb_rate && !sp.captive;
  out.targets = {{"altitude_m", alt ? sp.altitude_m : not_applicable},
                 {"climb_rate_m_s", climb ? sp.climb_rate_m_s : not_applicable},
                 {"roll_rad", sp.roll_rad},
                 {"pitch_rad", sp.pitch_rad},
                 {"yaw_rad", sp.yaw_rad},
                 {"speed_m_s", not_applicable}};
  out.errors = {{"altitude_m", e_alt}, {"climb_rate_m_s", e_climb}, {"roll_rad", e_roll},
                {"pitch_rad", e_pitch}, {"yaw_rad", e_yaw},         {"speed_m_s", not_applicable}};
  out.manipulated = {{"collective_rad", collective},
                     {"differential_collective_rad", roll},
                     {"disk_tilt_forward_rad", -pitch},
                     {"differential_disk_tilt_rad", yaw},
                     {"trim_collective_rad", trim.collective_rad},
                     {"trim_rpm", trim.rpm}};
  return out;
}

}  // namespace flightsim::control

namespace flightsim::control {

void TiltrotorLaw::save_state(util::StateWriter& out) const {
  for (const PdLoop* l : {&descent_, &altitude_, &roll_, &pitch_, &yaw_}) l->save_state(out);
  out.put(static_cast<double>(last_vertical_));
}

void TiltrotorLaw::restore_state(util::StateReader& in) {
  for (PdLoop* l : {&descent_, &altitude_, &roll_, &pitch_, &yaw_}) l->restore_state(in);
  last_vertical_ = static_cast<VerticalMode>(static_cast<int>(in.next()));
}

}  // namespace flightsim::control
