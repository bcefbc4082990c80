// SPDX-License-Identifier: MIT
// The mission as a phase machine (scenario MissionConfig): at each step it checks the
// current phase's end condition on state(n), moves on (possibly through several phases in
// one step), and turns the phase into a Setpoint, DOF modes and events. A pure function of
// the state sequence, so a repeated run takes the same transitions at the same steps.
//   captive_trim  body held (DOFs fixed by default), trim by rpm or collective;
//   hover         altitude (the phase's or the one it started at) and attitude;
//   descent       climb rate −descent_rate, attitude;
//   forward       altitude held, pitch from the speed loop within ±|pitch| (003 §3.1: to 60 km/h);
//   turn          roll target; the yaw target held at the phase's (the papers' law: the air
//                 turns the heading) or, turn_yaw: coordinated, ψ̇ = −g tan φ_t / V (a roll to
//                 port, φ < 0, turns the nose to port, ψ > 0); accelerating keeps the
//                 phase pitch, constant_speed holds the speed (003 §3.1).
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "flight_angles.hpp"
#include "scenario/scenario.hpp"
#include "setpoint.hpp"
#include "util/state_values.hpp"
#include "vehicle_state.hpp"

namespace flightsim::control {

struct MissionEvent {
  std::string kind;  // phase | rotor_stop
  std::string text;
};

struct PhaseCommand {
  std::size_t index = 0;
  Setpoint setpoint;
  std::array<scenario::DofMode, 6> dofs{};
  std::array<double, 6> prescribed{};
  bool trimming = false;                     // captive_trim: adjust the trim this step
  scenario::TrimBy trim_by = scenario::TrimBy::rpm;
  double trim_rate_per_s = 0.0;
  double rpm_scale = 1.0;                    // captive_trim spin-up: every rotor speed times this
  std::vector<MissionEvent> events;          // what happened at this step
};

class Mission {
 public:
  // An empty mission is one hover phase where the flight starts.
  Mission(const scenario::MissionConfig& mission, const scenario::Aircraft& aircraft, double gravity_m_s2);

  // state(n) and, when known, the measured lift (inertial +y aerodynamic force).
  [[nodiscard]] PhaseCommand step(const VehicleState& s, std::optional<double> lift_n, double dt_s);

  [[nodiscard]] const scenario::MissionPhase& phase() const { return phases_.at(index_); }
  [[nodiscard]] std::size_t phase_index() const noexcept { return index_; }
  [[nodiscard]] std::size_t phase_count() const noexcept { return phases_.size(); }

  // The phase, its start and timers, the turn's yaw and the stopped rotors, for a checkpoint.
  void save_state(util::StateWriter& out) const;
  void restore_state(util::StateReader& in);

 private:
  void enter(std::size_t index, const VehicleState& s, const FlightAngles& f, const std::string& why,
             std::vector<MissionEvent>& events);
  [[nodiscard]] bool finished(const VehicleState& s, const FlightAngles& f, std::optional<double> lift_n);
  [[nodiscard]] bool is_stable(const VehicleState& s, const FlightAngles& f) const;
  [[nodiscard]] Setpoint setpoint(const VehicleState& s, const FlightAngles& f, double dt_s);

  std::vector<scenario::MissionPhase> phases_;
  std::vector<std::string> rotor_names_;
  double weight_n_ = 0.0;
  double gravity_m_s2_ = 0.0;
  bool started_ = false;
  std::size_t index_ = 0;
  double phase_start_s_ = 0.0;
  double start_altitude_m_ = 0.0;
  double yaw_target_rad_ = 0.0;              // turn: integrated coordinated yaw
  std::optional<double> condition_since_s_;  // stable / lift_balanced: held since
  std::vector<bool> stopped_;
};

}  // namespace flightsim::control
