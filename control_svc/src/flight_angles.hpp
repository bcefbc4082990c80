// SPDX-License-Identifier: MIT
// The state seen the way the loops need it: Euler angles (common/frames/euler_angles.hpp:
// R = R_y(ψ) R_z(θ) R_x(φ)), the heading's horizontal direction, forward speed and
// acceleration along it.
#pragma once

#include <Eigen/Core>

#include "frames/euler_angles.hpp"
#include "vehicle_state.hpp"

namespace flightsim::control {

struct FlightAngles {
  frames::EulerAngles euler;
  Eigen::Vector3d heading = Eigen::Vector3d::UnitX();  // horizontal unit vector of the nose
  double forward_speed_m_s = 0.0;                       // ground speed along the heading
  double forward_accel_m_s2 = 0.0;
};

[[nodiscard]] FlightAngles flight_angles(const VehicleState& s);

// a − b wrapped into (−π, π].
[[nodiscard]] double angle_difference(double a, double b) noexcept;

}  // namespace flightsim::control
