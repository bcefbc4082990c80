// SPDX-License-Identifier: MIT
#include "meshgen/rotor_geometry.hpp"

#include "mesh_naming/blade_axes.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace flightsim::meshgen {

RotorFrame rotor_frame(const Vec3& hub, const Vec3& axis, int spin) {
  RotorFrame f;
  f.hub = hub;
  f.axis = normalized(axis);
  f.spin = spin >= 0 ? 1 : -1;
  // e1, e2 as the mesh contract places the blades (mesh_naming/blade_axes.hpp).
  const mesh_naming::RotorPlaneAxes plane = mesh_naming::rotor_plane_axes(f.axis);
  f.e1 = plane.e1, f.e2 = plane.e2;
  return f;
}

double chord_at(const BladeSpec& b, double r_m) noexcept {
  const double s = (r_m / b.radius_m - b.root_cutout) / (1.0 - b.root_cutout);
  return b.root_chord_m + (b.tip_chord_m - b.root_chord_m) * s;
}

double pitch_at(const BladeSpec& b, double r_m) noexcept {
  return b.collective_rad + b.twist_rad * (r_m / b.radius_m - 0.75) / (1.0 - b.root_cutout);
}

Vec3 blade_radial(const RotorFrame& f, const BladeSpec& b, int k) noexcept {
  const double psi = 2.0 * std::numbers::pi * k / b.blades;
  return std::cos(psi) * f.e1 + std::sin(psi) * f.e2;
}

Vec3 blade_tangent(const RotorFrame& f, const BladeSpec& b, int k) noexcept {
  return static_cast<double>(f.spin) * cross(f.axis, blade_radial(f, b, k));
}

Vec3 blade_point(const RotorFrame& f, const BladeSpec& b, int k, double r_m, SectionPoint p) noexcept {
  const Vec3 er = blade_radial(f, b, k), t = blade_tangent(f, b, k);
  const double th = pitch_at(b, r_m), c = chord_at(b, r_m);
  const Vec3 d = std::cos(th) * t + std::sin(th) * f.axis;
  const Vec3 n = -std::sin(th) * t + std::cos(th) * f.axis;
  return f.hub + r_m * er + c * ((0.25 - p.x) * d + p.y * n);
}

double blade_axial_extent(const BladeSpec& b, double r0_m, double r1_m) {
  const RotorFrame f = rotor_frame({0, 0, 0}, {0, 1, 0}, 1);
  double extent = 0.0;
  constexpr int n_r = 16, n_x = 60;
  for (int i = 0; i <= n_r; ++i) {
    const double r = r0_m + (r1_m - r0_m) * i / n_r;
    for (const bool upper : {true, false})
      for (const SectionPoint& p : naca4_surface(b.section, n_x, upper))
        extent = std::max(extent, std::abs(dot(blade_point(f, b, 0, r, p) - f.hub, f.axis)));
  }
  return extent;
}

double blade_volume(const BladeSpec& b) {
  const double c0 = b.root_chord_m, c1 = b.tip_chord_m;
  return naca4_area(b.section) * b.radius_m * (1.0 - b.root_cutout) * (c0 * c0 + c0 * c1 + c1 * c1) / 3.0;
}

}  // namespace flightsim::meshgen
