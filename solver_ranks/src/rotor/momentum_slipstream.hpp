// SPDX-License-Identifier: MIT
#pragma once
// A hovering rotor's slipstream from momentum theory, as a starting flow for resolved rotors:
// started from still air, a rotor's wake rolls up into a starting vortex that takes tens of
// revolutions to leave on coarse meshes (solver_ranks/README.md). On the axis of an actuator
// disk of radius R with induced velocity v_i the axial velocity is
//   w(a) = v_i (1 - a / sqrt(a^2 + R^2)),  a along the thrust axis from the hub,
// v_i at the disk, 0 far above, 2 v_i far below; across the stream tube of radius
// r_s = R sqrt(v_i / w), which carries the disk's mass flux, it is taken uniform, with its edge
// smoothed over 5 % of R. Away from the tube: still air. A kernel: numbers in, numbers out.
#include "geometry/vec3.hpp"

#include <cmath>

namespace flightsim::solver {

struct MomentumSlipstream {
  Vec3 hub{}, axis{0.0, 1.0, 0.0};  // axis: unit thrust direction (the wake goes the other way)
  double radius = 1.0;
  double induced = 0.0;             // v_i = sqrt(T / (2 rho A)), the solver's speed unit
};

// The axial speed w(a) of the stream tube, against the axis.
[[nodiscard]] inline double slipstream_speed(const MomentumSlipstream& s, double a) noexcept {
  return s.induced * (1.0 - a / std::sqrt(a * a + s.radius * s.radius));
}

// Stream-tube radius where the tube's speed is w (1000 R far above, where w vanishes).
[[nodiscard]] inline double slipstream_tube_radius_at_speed(const MomentumSlipstream& s, double w) noexcept {
  return w > 1e-6 * s.induced ? s.radius * std::sqrt(s.induced / w) : 1e3 * s.radius;
}

// Stream-tube radius at a along the axis.
[[nodiscard]] inline double slipstream_tube_radius(const MomentumSlipstream& s, double a) noexcept {
  return slipstream_tube_radius_at_speed(s, slipstream_speed(s, a));
}

// Velocity of the slipstream at x (the axis component only).
[[nodiscard]] inline Vec3 slipstream_velocity(const MomentumSlipstream& s, const Vec3& x) noexcept {
  const Vec3 d = x - s.hub;
  const double a = dot(d, s.axis), r = norm(d - a * s.axis);
  const double w = slipstream_speed(s, a);
  const double inside = 0.5 * (1.0 - std::tanh((r - slipstream_tube_radius_at_speed(s, w)) / (0.05 * s.radius)));
  return (-inside * w) * s.axis;
}

}  // namespace flightsim::solver
