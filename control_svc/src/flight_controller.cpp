// SPDX-License-Identifier: MIT
#include "flight_controller.hpp"

#include <stdexcept>

namespace flightsim::control {

FlightController::FlightController(const scenario::Aircraft& aircraft, const scenario::ControlConfig& control,
                                   const scenario::MissionConfig& mission, double gravity_m_s2, double dt_s)
    : aircraft_(aircraft),
      law_(control.law),
      dt_s_(dt_s),
      weight_n_(aircraft.mass_kg * gravity_m_s2),
      mission_(mission, aircraft, gravity_m_s2) {
  switch (control.law) {
    case scenario::ControlLaw::octorotor_pd:
      octorotor_.emplace(aircraft, control, gravity_m_s2);
      trim_rpm_ = octorotor_->default_trim_rpm();
      break;
    case scenario::ControlLaw::tiltrotor:
      tiltrotor_.emplace(aircraft, control);
      trim_rpm_ = tiltrotor_->default_trim().rpm;
      break;
    case scenario::ControlLaw::open_loop:
      throw std::invalid_argument("FlightController: open_loop has no feedback (open_loop_law.hpp)");
  }
}

void FlightController::trim(const PhaseCommand& cmd, std::optional<double> lift_n) {
  if (!cmd.trimming || !lift_n || weight_n_ <= 0.0) return;
  const double relative = cmd.trim_rate_per_s * dt_s_ * (weight_n_ - *lift_n) / weight_n_;
  if (cmd.trim_by == scenario::TrimBy::rpm) {
    trim_rpm_ *= 1.0 + 0.5 * relative;
  } else {
    collective_scale_ *= 1.0 + relative;
  }
}

ControlOutput FlightController::step(const VehicleState& s) {
  const std::optional<double> lift =
      s.aero_force_inertial_n ? std::optional<double>(s.aero_force_inertial_n->y()) : std::nullopt;
  const PhaseCommand cmd = mission_.step(s, lift, dt_s_);
  trim(cmd, lift);
  LawOutput law;
  if (octorotor_) {
    law = octorotor_->step(s, cmd.setpoint, trim_rpm_, dt_s_);
    for (RotorSetpoint& r : law.rotors) r.collective_rad *= collective_scale_;
  } else {
    const TiltrotorTrim t{trim_rpm_, tiltrotor_->default_trim().collective_rad * collective_scale_};
    law = tiltrotor_->step(s, cmd.setpoint, t, dt_s_);
  }
  for (RotorSetpoint& r : law.rotors) r.rpm *= cmd.rpm_scale;
  ControlOutput out;
  out.phase_index = cmd.index;
  out.phase = mission_.phase().name;
  out.rotors = std::move(law.rotors);
  out.targets = std::move(law.targets);
  out.errors = std::move(law.errors);
  out.errors.push_back({"lift_balance", lift && cmd.trimming ? (*lift - weight_n_) / weight_n_ : not_applicable});
  out.manipulated = std::move(law.manipulated);
  for (const RotorSetpoint& r : out.rotors) out.manipulated.push_back({r.rotor + ".rpm", r.rpm});
  out.dofs = cmd.dofs;
  out.prescribed = cmd.prescribed;
  out.events = cmd.events;
  return out;
}

}  // namespace flightsim::control

namespace flightsim::control {

void FlightController::save_state(util::StateWriter& out) const {
  mission_.save_state(out);
  if (octorotor_) octorotor_->save_state(out);
  if (tiltrotor_) tiltrotor_->save_state(out);
  out.put(trim_rpm_);
  out.put(collective_scale_);
}

void FlightController::restore_state(util::StateReader& in) {
  mission_.restore_state(in);
  if (octorotor_) octorotor_->restore_state(in);
  if (tiltrotor_) tiltrotor_->restore_state(in);
  trim_rpm_ = in.next();
  collective_scale_ = in.next();
  if (!in.done()) throw util::CheckpointError("the control checkpoint holds more than this controller's state (another law?)");
}

}  // namespace flightsim::control
