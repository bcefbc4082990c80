// SPDX-License-Identifier: MIT
// The lock-step loop of DESIGN §2 in one process: forces(n) from the rotor commands of step
// n − 1 (the fixture starts at hover_rpm), the rigid body advanced with the DOF modes of
// rotor_cmd(n), the controller answering state(n). No DDS; same order as the services.
#pragma once

#include <functional>
#include <vector>

#include "dynamics_svc/src/rigid_body_6dof.hpp"
#include "flight_controller.hpp"
#include "rotor_force_model.hpp"
#include "scenario/scenario.hpp"

namespace flightsim::control::testing {

struct Sample {
  double time_s;
  dynamics::BodyState state;
  frames::EulerAngles euler;
  ControlOutput control;
};

struct SimOptions {
  // Scales the true thrust coefficient against the controller's model (trim tests).
  double thrust_scale = 1.0;
};

inline std::vector<Sample> fly(const scenario::Scenario& s, const SimOptions& options = {},
                               const std::function<void(const Sample&)>& each = {}) {
  dynamics::MassProperties m;
  m.mass_kg = s.aircraft.mass_kg;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) m.inertia_kg_m2(i, j) = s.aircraft.inertia_kg_m2[3 * i + j];
  const dynamics::RigidBody6Dof body(m, s.dynamics.gravity_m_s2);
  FlightController controller(s.aircraft, s.control, s.mission, s.dynamics.gravity_m_s2, s.time.dt_s);
  scenario::Aircraft truth = s.aircraft;
  truth.thrust_coefficient_n_per_rpm2 *= options.thrust_scale;

  dynamics::BodyState st;
  st.position_m = {s.initial.position_m[0], s.initial.position_m[1], s.initial.position_m[2]};
  st.velocity_m_s = {s.initial.velocity_m_s[0], s.initial.velocity_m_s[1], s.initial.velocity_m_s[2]};
  st.attitude = frames::from_euler_angles({s.initial.roll_rad, s.initial.pitch_rad, s.initial.yaw_rad});
  std::vector<RotorSetpoint> previous;
  for (const auto& r : s.aircraft.rotors) {
    RotorSetpoint sp;
    sp.rotor = r.name;
    sp.rpm = r.hover_rpm;
    sp.collective_rad = r.collective_rad;
    previous.push_back(sp);
  }
  std::vector<Sample> out;
  out.reserve(static_cast<std::size_t>(s.time.steps) + 1);
  for (std::int64_t n = 0; n <= s.time.steps; ++n) {
    const BodyLoad load = rotor_load(truth, previous);  // forces(n)
    VehicleState v;
    v.step = st.step;
    v.time_s = st.time_s;
    v.position_m = st.position_m;
    v.velocity_m_s = st.velocity_m_s;
    v.attitude = st.attitude;
    v.body_rates_rad_s = st.body_rates_rad_s;
    v.acceleration_m_s2 = st.acceleration_m_s2;
    v.aero_force_inertial_n = st.attitude * load.force_body_n;
    ControlOutput c = controller.step(v);
    Sample sample{st.time_s, st, frames::euler_angles(st.attitude), c};
    if (each) each(sample);
    out.push_back(std::move(sample));
    if (n == s.time.steps) break;
    dynamics::DofConstraints dofs;
    for (std::size_t k = 0; k < 6; ++k) {
      dofs.mode[k] = c.dofs[k] == scenario::DofMode::fixed        ? dynamics::DofMode::fixed
                     : c.dofs[k] == scenario::DofMode::prescribed ? dynamics::DofMode::prescribed
                                                                  : dynamics::DofMode::free;
      dofs.prescribed_rate[k] = c.prescribed[k];
    }
    dynamics::Wrench w;
    w.force_inertial_n = st.attitude * load.force_body_n;
    w.moment_body_nm = load.moment_body_nm;
    st = body.step(st, w, s.time.dt_s, dofs);
    previous = out.back().control.rotors;
  }
  return out;
}

}  // namespace flightsim::control::testing
