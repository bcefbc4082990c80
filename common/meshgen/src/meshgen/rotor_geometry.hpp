// SPDX-License-Identifier: MIT
#pragma once
// Blade and rotor-zone geometry as numbers (no CAD): the linear chord and pitch laws, the
// rotor's frame and the map from a section point to body axes.
//
// Conventions (body axes, DESIGN §4): `axis` is the unit thrust axis; (e1, e2, axis) is
// right-handed, e1 the projection of body x on the rotor plane (of body y when the axis is
// along x); blade k lies along e_r(ψ_k), ψ_k = 2πk/N from e1. spin +1 turns counter-clockwise
// seen from the thrust side (ω = +axis Ω), so a blade moves along t = spin (axis × e_r) and its
// leading edge points along t. Pitch θ > 0 lifts the leading edge towards +axis; sections turn
// about the quarter chord (the pitch axis).
#include "meshgen/naca4.hpp"
#include "geometry/vec3.hpp"

namespace flightsim::meshgen {

struct BladeSpec {
  int blades = 0;
  double radius_m = 0.0;
  double root_chord_m = 0.0;  // at the root cutout
  double tip_chord_m = 0.0;   // at the tip (linear taper between)
  double root_cutout = 0.0;   // r/R where the blade begins
  double twist_rad = 0.0;     // pitch(tip) - pitch(root), linear in r
  double collective_rad = 0.0;  // pitch at 0.75 R
  Naca4 section;

  bool operator==(const BladeSpec&) const = default;
};

struct RotorFrame {
  Vec3 hub{}, axis{0.0, 1.0, 0.0}, e1{1.0, 0.0, 0.0}, e2{0.0, 0.0, -1.0};
  int spin = 1;
};

[[nodiscard]] RotorFrame rotor_frame(const Vec3& hub, const Vec3& axis, int spin);

// c(r) = c_root + (c_tip - c_root) (r/R - r_c) / (1 - r_c), extrapolated linearly inside the cutout.
[[nodiscard]] double chord_at(const BladeSpec& b, double r_m) noexcept;
// θ(r) = θ_0.75 + Δθ (r/R - 0.75) / (1 - r_c): θ(0.75 R) is the collective, θ(R) - θ(r_c R) the twist.
[[nodiscard]] double pitch_at(const BladeSpec& b, double r_m) noexcept;

// Unit vectors of blade k: radial e_r, direction of motion t (towards the leading edge).
[[nodiscard]] Vec3 blade_radial(const RotorFrame& f, const BladeSpec& b, int k) noexcept;
[[nodiscard]] Vec3 blade_tangent(const RotorFrame& f, const BladeSpec& b, int k) noexcept;

// Body-axis position of section point p (chord fractions) of blade k at radius r, in the plane
// normal to e_r: p_body = hub + r e_r + c [(1/4 - x) d + y n], d = cosθ t + sinθ axis (trailing
// to leading edge), n = -sinθ t + cosθ axis.
[[nodiscard]] Vec3 blade_point(const RotorFrame& f, const BladeSpec& b, int k, double r_m, SectionPoint p) noexcept;

// Largest |axial offset| of the blade surface from the rotor plane between r0 and r1 (sampled).
[[nodiscard]] double blade_axial_extent(const BladeSpec& b, double r0_m, double r1_m);

// Volume of one blade from the cutout to the tip: A0 ∫ c² dr = A0 (R - r_c R)(c0² + c0 c1 + c1²) / 3,
// A0 the section area per chord² (sections lie in planes normal to e_r, so Cavalieri applies).
[[nodiscard]] double blade_volume(const BladeSpec& b);

}  // namespace flightsim::meshgen
