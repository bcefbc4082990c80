// SPDX-License-Identifier: MIT
// The octorotor controller of study 001 §3.3 (eqs. 7–13): PD loops give the four manipulated
// variables in rpm,
//   throttle u_T = PD(altitude) or PD(climb rate),   aileron u_R = PD(roll),
//   elevator u_P = PD(pitch),                        rudder  u_Y = PD(yaw),
// and the mixing D = M u (mixing.hpp) spreads them over the rotors around the trim speed:
//   n_i = n_trim / √(cos φ cos θ) + D_i,
// (failure_aware instead allocates thrust over the turning rotors, trim included; see .cpp),
// the trim from T = A n² at the weight (003 eq. 7), raised so that a tilted aircraft still
// carries its weight. A forward-speed loop (003) sets the pitch target within a limit.
// Speeds are clamped to [rpm_min, rpm_max] when limited; stopped rotors get 0 rpm.
#pragma once

#include <vector>

#include "law_output.hpp"
#include "mixing.hpp"
#include "pd_loop.hpp"
#include "scenario/scenario.hpp"
#include "setpoint.hpp"
#include "vehicle_state.hpp"

namespace flightsim::control {

class OctorotorPdLaw {
 public:
  OctorotorPdLaw(const scenario::Aircraft& aircraft, const scenario::ControlConfig& control, double gravity_m_s2);

  // The rpm at which the N rotors carry the weight by T = A n² (or control's trim_rpm).
  [[nodiscard]] double default_trim_rpm() const noexcept { return default_trim_rpm_; }

  [[nodiscard]] LawOutput step(const VehicleState& s, const Setpoint& sp, double trim_rpm, double dt_s);

  // Vertical integrators restart when the vertical mode changes.
  void reset_vertical() noexcept;

  // What the law carries from step to step (integrals, vertical mode, the stopped set), for a
  // checkpoint; restoring solves the allocation for that set again (deterministic).
  void save_state(util::StateWriter& out) const;
  void restore_state(util::StateReader& in);

  [[nodiscard]] const Allocation& allocation() const noexcept { return allocation_; }

 private:
  void update_allocation(const std::vector<bool>& stopped);

  scenario::Aircraft aircraft_;
  scenario::ControlConfig control_;
  MixerRows rows_;
  Allocation allocation_;
  std::vector<bool> allocated_for_;  // the stopped set allocation_ was solved for
  double default_trim_rpm_ = 0.0;
  PdLoop roll_, pitch_, yaw_, altitude_, climb_rate_;
  VerticalMode last_vertical_ = VerticalMode::altitude;
};

}  // namespace flightsim::control
