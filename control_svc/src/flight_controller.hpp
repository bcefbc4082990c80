// SPDX-License-Identifier: MIT
// control_svc's domain entry point: the mission (mission.hpp) feeding the aircraft's
// control law (octorotor_pd_law.hpp or tiltrotor_law.hpp), plus the captive trim. One
// call per step, state(n) in, rotor setpoints, telemetry, DOF modes and events out. No DDS.
//
// Captive trim (000 §3.2 step 2, and an octorotor spin-up): while the body is held, the
// trim moves by trim_rate·dt·(W − L)/W per step (relative), on the collective, or on the
// rpm with half that (T ∝ n²), L being the measured lift; it stays as the feed-forward
// trim of every later phase.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "law_output.hpp"
#include "mission.hpp"
#include "octorotor_pd_law.hpp"
#include "scenario/scenario.hpp"
#include "tiltrotor_law.hpp"
#include "vehicle_state.hpp"

namespace flightsim::control {

struct ControlOutput {
  std::size_t phase_index = 0;
  std::string phase;
  std::vector<RotorSetpoint> rotors;
  Channels targets;
  Channels errors;
  Channels manipulated;                 // the law's variables, then <rotor>.rpm per rotor
  std::array<scenario::DofMode, 6> dofs{};
  std::array<double, 6> prescribed{};
  std::vector<MissionEvent> events;
};

class FlightController {
 public:
  // law must be octorotor_pd or tiltrotor.
  FlightController(const scenario::Aircraft& aircraft, const scenario::ControlConfig& control,
                   const scenario::MissionConfig& mission, double gravity_m_s2, double dt_s);

  [[nodiscard]] ControlOutput step(const VehicleState& s);

  [[nodiscard]] double trim_rpm() const noexcept { return trim_rpm_; }
  [[nodiscard]] double collective_scale() const noexcept { return collective_scale_; }
  [[nodiscard]] const Mission& mission() const noexcept { return mission_; }

  // Everything carried from one step to the next (mission, law, trim), for a checkpoint: a
  // controller restored from it answers the following states as the saved one would have.
  void save_state(util::StateWriter& out) const;
  void restore_state(util::StateReader& in);

 private:
  void trim(const PhaseCommand& cmd, std::optional<double> lift_n);

  scenario::Aircraft aircraft_;
  scenario::ControlLaw law_;
  double dt_s_;
  double weight_n_;
  Mission mission_;
  std::optional<OctorotorPdLaw> octorotor_;
  std::optional<TiltrotorLaw> tiltrotor_;
  double trim_rpm_ = 0.0;
  double collective_scale_ = 1.0;
};

}  // namespace flightsim::control
