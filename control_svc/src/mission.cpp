// SPDX-License-Identifier: MIT
#include "mission.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "scenario/scenario_names.hpp"

namespace flightsim::control {
namespace {

using scenario::PhaseEnd;
using scenario::PhaseKind;

// Times compare with a margin far below any step, so that "after 0.5 s" at dt = 0.002 s
// ends on step 250 and not one later by round-off.
constexpr double time_margin_s = 1e-9;

std::string phase_label(const scenario::MissionPhase& p, std::size_t index, std::size_t count) {
  return "phase " + std::to_string(index + 1) + "/" + std::to_string(count) + " '" + p.name + "' (" +
         std::string(scenario::name_of(p.kind)) + ")";
}

std::string until_text(const scenario::PhaseUntil& u) {
  char text[96];
  switch (u.kind) {
    case PhaseEnd::never: return "never";
    case PhaseEnd::after_s: std::snprintf(text, sizeof text, "after %.6g s", u.value); return text;
    case PhaseEnd::at_s: std::snprintf(text, sizeof text, "at t = %.6g s", u.value); return text;
    case PhaseEnd::stable: std::snprintf(text, sizeof text, "stable for %.6g s", u.stable.hold_s); return text;
    case PhaseEnd::lift_balanced:
      std::snprintf(text, sizeof text, "lift within %.3g of weight for %.6g s", u.value, u.hold_s);
      return text;
    case PhaseEnd::speed_reached:
      std::snprintf(text, sizeof text, "speed within %.4g m/s of target", u.value);
      return text;
    case PhaseEnd::yaw_beyond:
      std::snprintf(text, sizeof text, "|yaw| beyond %.4g deg", u.value * 180.0 / std::numbers::pi);
      return text;
  }
  return "?";
}

}  // namespace

Mission::Mission(const scenario::MissionConfig& mission, const scenario::Aircraft& aircraft, double gravity_m_s2)
    : phases_(mission.phases), weight_n_(aircraft.mass_kg * gravity_m_s2), gravity_m_s2_(gravity_m_s2) {
  if (phases_.empty()) {
    scenario::MissionPhase hover;
    hover.name = "hover";
    phases_.push_back(hover);
  }
  for (const auto& r : aircraft.rotors) rotor_names_.push_back(r.name);
  stopped_.assign(rotor_names_.size(), false);
}

void Mission::enter(std::size_t index, const VehicleState& s, const FlightAngles& f, const std::string& why,
                    std::vector<MissionEvent>& events) {
  index_ = index;
  phase_start_s_ = s.time_s;
  start_altitude_m_ = s.position_m.y();
  yaw_target_rad_ = f.euler.yaw_rad;
  condition_since_s_.reset();
  const auto& p = phases_[index];
  events.push_back({"phase", phase_label(p, index, phases_.size()) + " starts" + (why.empty() ? "" : ": " + why)});
  std::string names;
  for (const std::string& name : p.stop_rotors) {
    const auto it = std::find(rotor_names_.begin(), rotor_names_.end(), name);
    if (it == rotor_names_.end()) continue;  // the loader checked the names
    const auto k = static_cast<std::size_t>(it - rotor_names_.begin());
    if (stopped_[k]) continue;
    stopped_[k] = true;
    names += (names.empty() ? "" : ", ") + name;
  }
  if (!names.empty()) events.push_back({"rotor_stop", "stopped " + names + " at the start of '" + p.name + "'"});
}

bool Mission::is_stable(const VehicleState& s, const FlightAngles& f) const {
  const auto& p = phases_[index_];
  const auto& c = p.until.stable;
  const bool attitude = std::abs(angle_difference(p.roll_rad, f.euler.roll_rad)) <= c.attitude_rad &&
                        std::abs(angle_difference(p.pitch_rad, f.euler.pitch_rad)) <= c.attitude_rad &&
                        std::abs(angle_difference(p.yaw_rad, f.euler.yaw_rad)) <= c.attitude_rad;
  const bool rates = s.body_rates_rad_s.cwiseAbs().maxCoeff() <= c.rate_rad_s;
  bool vertical = true;
  if (p.kind == PhaseKind::descent) {
    vertical = std::abs(-p.descent_rate_m_s - s.velocity_m_s.y()) <= c.vertical_speed_m_s;
  } else if (p.kind != PhaseKind::captive_trim) {
    const double target = p.has_altitude ? p.altitude_m : start_altitude_m_;
    vertical = std::abs(target - s.position_m.y()) <= c.altitude_m &&
               std::abs(s.velocity_m_s.y()) <= c.vertical_speed_m_s;
  }
  return attitude && rates && vertical;
}

bool Mission::finished(const VehicleState& s, const FlightAngles& f, std::optional<double> lift_n) {
  const auto& p = phases_[index_];
  const auto& u = p.until;
  // A condition that must hold for hold_s: true once it has held that long.
  auto held = [&](bool now, double hold_s) {
    if (!now) {
      condition_since_s_.reset();
      return false;
    }
    if (!condition_since_s_) condition_since_s_ = s.time_s;
    return s.time_s - *condition_since_s_ >= hold_s - time_margin_s;
  };
  switch (u.kind) {
    case PhaseEnd::never: return false;
    case PhaseEnd::after_s: return s.time_s - phase_start_s_ >= u.value - time_margin_s;
    case PhaseEnd::at_s: return s.time_s >= u.value - time_margin_s;
    case PhaseEnd::stable: return held(is_stable(s, f), u.stable.hold_s);
    case PhaseEnd::lift_balanced:
      if (p.kind == PhaseKind::captive_trim && s.time_s - phase_start_s_ < p.spin_up_s) return false;
      return held(lift_n.has_value() && std::abs(*lift_n - weight_n_) <= u.value * weight_n_, u.hold_s);
    case PhaseEnd::speed_reached: return std::abs(p.speed_m_s - f.forward_speed_m_s) <= u.value;
    case PhaseEnd::yaw_beyond: return std::abs(f.euler.yaw_rad) >= u.value;
  }
  return false;
}

Setpoint Mission::setpoint(const VehicleState& s, const FlightAngles& f, double dt_s) {
  const auto& p = phases_[index_];
  Setpoint sp;
  sp.stopped = stopped_;
  sp.roll_rad = p.roll_rad;
  sp.pitch_rad = p.pitch_rad;
  sp.yaw_rad = p.yaw_rad;
  sp.altitude_m = p.has_altitude ? p.altitude_m : start_altitude_m_;
  switch (p.kind) {
    case PhaseKind::captive_trim:
      sp.captive = true;
      sp.altitude_m = s.position_m.y();
      break;
    case PhaseKind::hover:
      break;
    case PhaseKind::descent:
      sp.vertical = VerticalMode::climb_rate;
      sp.climb_rate_m_s = -p.descent_rate_m_s;
      break;
    case PhaseKind::forward:
      sp.hold_speed = true;
      sp.speed_m_s = p.speed_m_s;
      sp.pitch_limit_rad = std::abs(p.pitch_rad);
      break;
    case PhaseKind::turn: {
      if (p.turn_yaw == scenario::TurnYaw::coordinated) {
        const double v = std::max(f.forward_speed_m_s, 1.0);  // no turn rate from a standstill
        sp.yaw_rate_rad_s = -gravity_m_s2_ * std::tan(p.roll_rad) / v;
        yaw_target_rad_ += sp.yaw_rate_rad_s * dt_s;
        sp.yaw_rad = yaw_target_rad_;
      } else if (p.turn_yaw == scenario::TurnYaw::free) {
        sp.yaw_rad = f.euler.yaw_rad;  // no heading error: the rate term alone
      }
      if (p.turn_mode == scenario::TurnMode::constant_speed) {
        sp.hold_speed = true;
        sp.speed_m_s = p.speed_m_s;
        sp.pitch_limit_rad = std::abs(p.pitch_rad);
      }
      break;
    }
  }
  return sp;
}

PhaseCommand Mission::step(const VehicleState& s, std::optional<double> lift_n, double dt_s) {
  PhaseCommand cmd;
  const FlightAngles f = flight_angles(s);
  if (!started_) {
    started_ = true;
    enter(0, s, f, "", cmd.events);
  }
  // At most one pass through all phases per step (each can end at once, e.g. after_s: 0).
  for (std::size_t guard = 0; guard < phases_.size() && index_ + 1 < phases_.size(); ++guard) {
    if (!finished(s, f, lift_n)) break;
    const std::string why = phases_[index_].name + " ended, " + until_text(phases_[index_].until);
    enter(index_ + 1, s, f, why, cmd.events);
  }
  const auto& p = phases_[index_];
  cmd.index = index_;
  cmd.setpoint = setpoint(s, f, dt_s);
  cmd.dofs = p.dofs;
  cmd.prescribed = p.prescribed;
  // Spin-up: speeds ramp from 0; no trimming (nor end of the phase) until they are up.
  const bool spinning_up = p.kind == PhaseKind::captive_trim && s.time_s - phase_start_s_ < p.spin_up_s;
  if (spinning_up) cmd.rpm_scale = std::max(0.0, (s.time_s - phase_start_s_) / p.spin_up_s);
  cmd.trimming = p.kind == PhaseKind::captive_trim && !spinning_up;
  cmd.trim_by = p.trim_by;
  cmd.trim_rate_per_s = p.trim_rate_per_s;
  return cmd;
}

}  // namespace flightsim::control

namespace flightsim::control {

void Mission::save_state(util::StateWriter& out) const {
  out.put(started_ ? 1.0 : 0.0);
  out.put(static_cast<double>(index_));
  out.put(phase_start_s_);
  out.put(start_altitude_m_);
  out.put(yaw_target_rad_);
  out.put(condition_since_s_ ? 1.0 : 0.0);
  out.put(condition_since_s_.value_or(0.0));
  out.put(static_cast<double>(stopped_.size()));
  for (const bool b : stopped_) out.put(b ? 1.0 : 0.0);
}

void Mission::restore_state(util::StateReader& in) {
  started_ = in.next() != 0.0;
  index_ = static_cast<std::size_t>(in.next());
  phase_start_s_ = in.next();
  start_altitude_m_ = in.next();
  yaw_target_rad_ = in.next();
  const bool since = in.next() != 0.0;
  const double since_s = in.next();
  condition_since_s_ = since ? std::optional<double>(since_s) : std::nullopt;
  stopped_.assign(static_cast<std::size_t>(in.next()), false);
  for (std::size_t i = 0; i < stopped_.size(); ++i) stopped_[i] = in.next() != 0.0;
  if (index_ >= phases_.size() || stopped_.size() != rotor_names_.size())
    throw util::CheckpointError("the control checkpoint is of another mission or aircraft (phase " +
                                std::to_string(index_) + " of " + std::to_string(phases_.size()) + ", " +
                                std::to_string(stopped_.size()) + " rotors)");
}

}  // namespace flightsim::control
