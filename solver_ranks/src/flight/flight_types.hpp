// SPDX-License-Identifier: MIT
#pragma once
// What crosses the seam between the flight driver and its port (the bus, or a captive
// schedule), in SI: the body's state at a step, one command per aircraft rotor, and the loads
// of named parts. The port converts samples to and from these; the models convert them to
// solver units. No DDS and no numerics here.
#include "motion/rigid_pose.hpp"
#include "numerics/units.hpp"
#include "geometry/vec3.hpp"

#include <cstdint>
#include <string>

namespace flightsim::solver {

// The rigid body at step `step`: inertial position of the CG (m), attitude (body to inertial),
// inertial velocity (m/s), body rates (rad/s).
struct BodyState {
  std::int64_t step = 0;
  double time_s = 0.0;
  Vec3 position_m{};
  Quaternion attitude{};
  Vec3 velocity_m_s{};
  Vec3 rates_rad_s{};
};

// One rotor's command (the aircraft file's order): signed rpm (positive turns it its own
// `spin` way), blade pitch, nacelle tilt about its tilt line.
struct RotorCommand {
  double rpm = 0.0;
  double collective_rad = 0.0, cyclic_lateral_rad = 0.0, cyclic_longitudinal_rad = 0.0;
  double tilt_rad = 0.0;
  bool stopped = false;
};

// The air's load on a named part (a wall patch, a rotor, the fixture's whole aircraft), this
// rank's share: force (N) and moment about the CG (N m), in body and inertial axes.
struct PartLoad {
  std::string part;
  Vec3 force_body_n{}, moment_body_nm{}, force_inertial_n{}, moment_inertial_nm{};
};


}  // namespace flightsim::solver
