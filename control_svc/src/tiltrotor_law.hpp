// SPDX-License-Identifier: MIT
// The tiltrotor controller of study 000 §3.2, helicopter mode:
//   vertical: collective θ_c = θ_trim + PD(descent rate) (or PD(altitude) in a hover);
//   roll:  differential collective, θ_i = θ_c − side_i u_R (side −1 port, +1 starboard): the
//          port rotor pulls harder for φ > 0 (M_x = −z T);
//   pitch: both disks tilted together, forwards by c = −u_P (c > 0 tilts the thrust forward,
//          +x; above the CG that pitches the nose down, M_z = −y F_x);
//   yaw:   differentially, c_i = c + side_i u_Y (starboard forward turns the nose to port,
//          M_y = z F_x).
// The proprotors are gimballed (aircraft file `hub: gimballed`): their tip-path plane follows
// the cyclic a quarter turn behind the pitch, so a disk tilts forward by c under the
// longitudinal cyclic θ1s = −c (pitch least on the blade a quarter turn past aft, most a
// quarter turn before it; rotor/actuator_disk.hpp).
// Collective within [collective_min, collective_max], cyclic within ±cyclic_max; the rotors
// turn at the trim speed (the aircraft's hover_rpm unless trimmed by rpm).
#pragma once

#include <vector>

#include "law_output.hpp"
#include "pd_loop.hpp"
#include "scenario/scenario.hpp"
#include "setpoint.hpp"
#include "vehicle_state.hpp"

namespace flightsim::control {

struct TiltrotorTrim {
  double rpm = 0.0;
  double collective_rad = 0.0;
};

class TiltrotorLaw {
 public:
  TiltrotorLaw(const scenario::Aircraft& aircraft, const scenario::ControlConfig& control);

  // hover_rpm and collective of the aircraft file (the design trim).
  [[nodiscard]] TiltrotorTrim default_trim() const noexcept { return default_trim_; }

  [[nodiscard]] LawOutput step(const VehicleState& s, const Setpoint& sp, const TiltrotorTrim& trim, double dt_s);

  // The integrals and the vertical mode, for a checkpoint.
  void save_state(util::StateWriter& out) const;
  void restore_state(util::StateReader& in);

 private:
  scenario::Aircraft aircraft_;
  scenario::ControlConfig control_;
  TiltrotorTrim default_trim_;
  PdLoop descent_, altitude_, roll_, pitch_, yaw_;
  VerticalMode last_vertical_ = VerticalMode::altitude;
};

}  // namespace flightsim::control
