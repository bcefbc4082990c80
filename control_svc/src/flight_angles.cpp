// SPDX-License-Identifier: MIT
#include "flight_angles.hpp"

#include <cmath>
#include <numbers>

namespace flightsim::control {

FlightAngles flight_angles(const VehicleState& s) {
  FlightAngles f;
  f.euler = frames::euler_angles(s.attitude);
  // The yaw angle alone fixes the heading (R_y(ψ) x̂ = (cos ψ, 0, −sin ψ)), also when pitched.
  f.heading = Eigen::Vector3d(std::cos(f.euler.yaw_rad), 0.0, -std::sin(f.euler.yaw_rad));
  f.forward_speed_m_s = s.velocity_m_s.dot(f.heading);
  f.forward_accel_m_s2 = s.acceleration_m_s2.dot(f.heading);
  return f;
}

double angle_difference(double a, double b) noexcept {
  constexpr double two_pi = 2.0 * std::numbers::pi;
  double d = std::remainder(a - b, two_pi);  // in [−π, π]
  if (d <= -std::numbers::pi) d += two_pi;
  return d;
}

}  // namespace flightsim::control
