// SPDX-License-Identifier: MIT
#pragma once
// Where a meshed rotor's blades lie, part of the mesh contract (naming.hpp): meshgen places
// blade k along its pitch axis e_r(psi_k) = cos psi_k e1 + sin psi_k e2, psi_k = 2 pi k / N,
// with the rotor at rest, and the solver turns pitch zone pitch_<R>_<k> about that line
// through the hub. (e1, e2, axis) is right-handed; e1 is body x projected on the rotor plane,
// or body y where the axis lies (nearly) along x. Header-only (metres or any unit).
#include "geometry/vec3.hpp"
#include <cmath>
#include <numbers>

namespace flightsim::mesh_naming {

struct RotorPlaneAxes {
  Vec3 e1, e2;
};

// The rotor plane's axes for a unit thrust axis.
[[nodiscard]] inline RotorPlaneAxes rotor_plane_axes(const Vec3& axis) noexcept {
  const Vec3 ref = std::abs(axis.x) > 0.9 ? Vec3{0.0, 1.0, 0.0} : Vec3{1.0, 0.0, 0.0};
  const Vec3 e = ref - dot(ref, axis) * axis;
  const double n = norm(e);
  const Vec3 e1{e.x / n, e.y / n, e.z / n};
  return {e1, cross(axis, e1)};
}

// Blade k of n's pitch axis (unit, from the hub) with the rotor at rest.
[[nodiscard]] inline Vec3 blade_pitch_axis(const Vec3& axis, int k, int n) noexcept {
  const RotorPlaneAxes p = rotor_plane_axes(axis);
  const double psi = 2.0 * std::numbers::pi * k / n;
  return std::cos(psi) * p.e1 + std::sin(psi) * p.e2;
}

}  // namespace flightsim::mesh_naming
