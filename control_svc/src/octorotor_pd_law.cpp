// SPDX-License-Identifier: MIT
#include "octorotor_pd_law.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "flight_angles.hpp"
#include "open_loop_law.hpp"

namespace flightsim::control {

OctorotorPdLaw::OctorotorPdLaw(const scenario::Aircraft& aircraft, const scenario::ControlConfig& control,
                               double gravity_m_s2)
    : aircraft_(aircraft),
      control_(control),
      rows_(mixer_rows(aircraft)),
      roll_(control.octorotor_pd.roll),
      pitch_(control.octorotor_pd.pitch),
      yaw_(control.octorotor_pd.yaw),
      altitude_(control.octorotor_pd.altitude),
      climb_rate_(control.octorotor_pd.climb_rate) {
  const double n = static_cast<double>(aircraft.rotors.size());
  if (n == 0.0 || aircraft.thrust_coefficient_n_per_rpm2 <= 0.0) {
    throw std::invalid_argument("octorotor_pd: the aircraft needs rotors and a thrust coefficient A > 0");
  }
  default_trim_rpm_ = control.octorotor_pd.trim_rpm > 0.0
                          ? control.octorotor_pd.trim_rpm
                          : std::sqrt(aircraft.mass_kg * gravity_m_s2 / (n * aircraft.thrust_coefficient_n_per_rpm2));
  update_allocation(std::vector<bool>(aircraft.rotors.size(), false));
}

void OctorotorPdLaw::update_allocation(const std::vector<bool>& stopped) {
  if (!allocated_for_.empty() && stopped == allocated_for_) return;
  std::vector<bool> active(stopped.size(), true);
  if (control_.octorotor_pd.allocation == scenario::Allocation::failure_aware) {
    for (std::size_t i = 0; i < stopped.size(); ++i) active[i] = !stopped[i];
  }
  allocation_ = allocation_matrix(rows_, active);
  allocated_for_ = stopped;
}

void OctorotorPdLaw::reset_vertical() noexcept {
  altitude_.reset();
  climb_rate_.reset();
}

LawOutput OctorotorPdLaw::step(const VehicleState& s, const Setpoint& sp, double trim_rpm, double dt_s) {
  const std::size_t n = aircraft_.rotors.size();
  std::vector<bool> stopped = sp.stopped;
  stopped.resize(n, false);
  update_allocation(stopped);
  if (sp.vertical != last_vertical_) reset_vertical();
  last_vertical_ = sp.vertical;

  const FlightAngles f = flight_angles(s);
  const Eigen::Vector3d& w = s.body_rates_rad_s;
  double pitch_target = sp.pitch_rad;
  double speed_error = not_applicable;
  if (sp.hold_speed) {
    // Nose down (θ < 0) to speed up; damped by the forward acceleration.
    speed_error = sp.speed_m_s - f.forward_speed_m_s;
    const auto& g = control_.octorotor_pd.speed;
    pitch_target = std::clamp(-(g.kp * speed_error) + g.kd * f.forward_accel_m_s2, -sp.pitch_limit_rad,
                              sp.pitch_limit_rad);
  }
  const double e_roll = angle_difference(sp.roll_rad, f.euler.roll_rad);
  const double e_pitch = angle_difference(pitch_target, f.euler.pitch_rad);
  const double e_yaw = angle_difference(sp.yaw_rad, f.euler.yaw_rad);
  double e_alt = not_applicable, e_climb = not_applicable;
  double throttle = 0.0, aileron = 0.0, elevator = 0.0, rudder = 0.0;
  if (!sp.captive) {
    aileron = roll_.step(e_roll, w.x(), dt_s);
    elevator = pitch_.step(e_pitch, w.z(), dt_s);
    rudder = yaw_.step(e_yaw, w.y() - sp.yaw_rate_rad_s, dt_s);
    if (sp.vertical == VerticalMode::altitude) {
      e_alt = sp.altitude_m - s.position_m.y();
      throttle = altitude_.step(e_alt, s.velocity_m_s.y(), dt_s);
    } else {
      e_climb = sp.climb_rate_m_s - s.velocity_m_s.y();
      throttle = climb_rate_.step(e_climb, s.acceleration_m_s2.y(), dt_s);
    }
  }
  const double tilt = std::max(std::cos(f.euler.roll_rad) * std::cos(f.euler.pitch_rad), 0.5);
  const double base = sp.captive ? trim_rpm : trim_rpm / std::sqrt(tilt);
  const Eigen::Vector4d u(throttle, aileron, elevator, rudder);
  const auto count = static_cast<Eigen::Index>(n);
  Eigen::VectorXd speeds;
  if (control_.octorotor_pd.allocation == scenario::Allocation::fixed) {
    speeds = Eigen::VectorXd::Constant(count, base) + allocation_ * u;  // eq. 13 around the trim (001)
  } else {
    // Failure-aware: allocate thrust, T = M_active (M̄ 1 T_trim + (dT/dn) u), so that the
    // turning rotors also take over the stopped ones' share of the trim, then n = √(T/A)
    // (signed). With every rotor turning this is n_trim + M u to first order.
    const double a = aircraft_.thrust_coefficient_n_per_rpm2;
    const Eigen::VectorXd trim_thrust = Eigen::VectorXd::Constant(count, a * base * base);
    const Eigen::VectorXd thrust = allocation_ * (rows_ * trim_thrust + 2.0 * a * base * u);
    speeds = thrust.unaryExpr([a](double t) { return std::copysign(std::sqrt(std::abs(t) / a), t); });
  }

  LawOutput out;
  out.rotors.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    RotorSetpoint& r = out.rotors[i];
    r.rotor = aircraft_.rotors[i].name;
    r.collective_rad = aircraft_.rotors[i].collective_rad;
    r.stopped = stopped[i];
    r.rpm = stopped[i] ? 0.0 : limit_rpm(speeds(static_cast<Eigen::Index>(i)), control_);
  }
  const bool alt = sp.vertical == VerticalMode::altitude && !sp.captive;
  const bool climb = sp.vertical == VerticalMode::climb_rate && !sp.captive;
  out.targets = {{"altitude_m", alt ? sp.altitude_m : not_applicable},
                 {"climb_rate_m_s", climb ? sp.climb_rate_m_s : not_applicable},
                 {"roll_rad", sp.roll_rad},
                 {"pitch_rad", pitch_target},
                 {"yaw_rad", sp.yaw_rad},
                 {"speed_m_s", sp.hold_speed ? sp.speed_m_s : not_applicable}};
  out.errors = {{"altitude_m", e_alt},     {"climb_rate_m_s", e_climb}, {"roll_rad", e_roll},
                {"pitch_rad", e_pitch},    {"yaw_rad", e_yaw},          {"speed_m_s", speed_error}};
  out.manipulated = {{"throttle_rpm", throttle}, {"aileron_rpm", aileron}, {"elevator_rpm", elevator},
                     {"rudder_rpm", rudder},     {"trim_rpm", base}};
  return out;
}

}  // namespace flightsim::control

namespace flightsim::control {

void OctorotorPdLaw::save_state(util::StateWriter& out) const {
  for (const PdLoop* l : {&roll_, &pitch_, &yaw_, &altitude_, &climb_rate_}) l->save_state(out);
  out.put(static_cast<double>(last_vertical_));
  out.put(static_cast<double>(allocated_for_.size()));
  for (const bool b : allocated_for_) out.put(b ? 1.0 : 0.0);
}

void OctorotorPdLaw::restore_state(util::StateReader& in) {
  for (PdLoop* l : {&roll_, &pitch_, &yaw_, &altitude_, &climb_rate_}) l->restore_state(in);
  last_vertical_ = static_cast<VerticalMode>(static_cast<int>(in.next()));
  std::vector<bool> stopped(static_cast<std::size_t>(in.next()));
  for (std::size_t i = 0; i < stopped.size(); ++i) stopped[i] = in.next() != 0.0;
  if (stopped.size() != aircraft_.rotors.size())
    throw util::CheckpointError("the control checkpoint is of an aircraft with " + std::to_string(stopped.size()) +
                                " rotors; this one has " + std::to_string(aircraft_.rotors.size()));
  allocated_for_.clear();
  update_allocation(stopped);
}

}  // namespace flightsim::control
