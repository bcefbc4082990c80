// SPDX-License-Identifier: MIT
#pragma once
// Where a meshed rotor's blades lie, part of the mesh contract (naming.hpp): meshgen places
// blade k along its pitch axis e_r(psi_k) = cos psi_k e1 + sin psi_k e2, psi_k = 2 pi k / N,
// with the rotor at rest, and the solver turns pitch zone pitch_<R>_<k> about that line
// through the hub. (e1, e2, axis) is right-handed; e1 is body x projected on the rotor plane,
// or body y where the axis lies (nearly) along x. Header-only, plain arrays (metres or any unit).
#include <array>
#include <cmath>
#include <numbers>

namespace flightsim::mesh_naming {

using Axis3 = std::array<double, 3>;

struct RotorPlaneAxes {
  Axis3 e1, e2;
};

// The rotor plane's axes for a unit thrust axis.
[[nodiscard]] inline RotorPlaneAxes rotor_plane_axes(const Axis3& axis) noexcept {
  Axis3 ref{1.0, 0.0, 0.0};
  if (std::abs(axis[0]) > 0.9) ref = {0.0, 1.0, 0.0};
  const double along = ref[0] * axis[0] + ref[1] * axis[1] + ref[2] * axis[2];
  Axis3 e1{ref[0] - along * axis[0], ref[1] - along * axis[1], ref[2] - along * axis[2]};
  const double n = std::sqrt(e1[0] * e1[0] + e1[1] * e1[1] + e1[2] * e1[2]);
  e1 = {e1[0] / n, e1[1] / n, e1[2] / n};
  const Axis3 e2{axis[1] * e1[2] - axis[2] * e1[1], axis[2] * e1[0] - axis[0] * e1[2], axis[0] * e1[1] - axis[1] * e1[0]};
  return {e1, e2};
}

// Blade k of n's pitch axis (unit, from the hub) with the rotor at rest.
[[nodiscard]] inline Axis3 blade_pitch_axis(const Axis3& axis, int k, int n) noexcept {
  const RotorPlaneAxes p = rotor_plane_axes(axis);
  const double psi = 2.0 * std::numbers::pi * k / n, c = std::cos(psi), s = std::sin(psi);
  return {c * p.e1[0] + s * p.e2[0], c * p.e1[1] + s * p.e2[1], c * p.e1[2] + s * p.e2[2]};
}

}  // namespace flightsim::mesh_naming
