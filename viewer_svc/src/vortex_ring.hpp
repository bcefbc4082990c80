// SPDX-License-Identifier: MIT
// An analytic vortex ring for tests, the field fixture and the benchmark: a Lamb-Oseen
// swirl about the ring's core circle, u = Gamma / (2 pi rho) (1 - exp(-rho^2 / a^2)) around the
// core, rho = distance to the core circle (the thin-ring approximation, no self-induced drift).
// Speed depends on rho only, so every speed isosurface is an exact torus.
#pragma once

#include <cmath>
#include <numbers>

#include "viewer_svc/src/lattice.hpp"
#include "viewer_svc/src/view_math.hpp"

namespace flightsim::viewer {

struct VortexRing {
  Vec3 centre{};
  Vec3 axis{0.0, 1.0, 0.0};  // unit; the flow through the ring goes along +axis
  double ring_radius_m = 1.0;
  double core_radius_m = 0.2;
  double circulation_m2_s = 10.0;

  // Distance to the core circle and the unit swirl direction at p.
  void core_frame(const Vec3& p, double& rho, Vec3& swirl) const {
    const Vec3 r = p - centre;
    const double along = dot(r, axis);
    Vec3 in_plane = r - along * axis;
    const double radial = norm(in_plane);
    const Vec3 e_r = radial > 1e-12 ? (1.0 / radial) * in_plane : Vec3{1.0, 0.0, 0.0} - dot({1.0, 0.0, 0.0}, axis) * axis;
    const Vec3 d = (radial - ring_radius_m) * normalized_or_zero(e_r) + along * axis;  // core point -> p
    rho = norm(d);
    const Vec3 tangent = cross(axis, normalized_or_zero(e_r));
    swirl = rho > 1e-12 ? cross(tangent, (1.0 / rho) * d) : Vec3{0.0, 0.0, 0.0};
  }

  [[nodiscard]] double speed_at_rho(double rho) const {
    if (rho < 1e-12) return 0.0;
    return circulation_m2_s / (2.0 * std::numbers::pi * rho) * (1.0 - std::exp(-rho * rho / (core_radius_m * core_radius_m)));
  }

  [[nodiscard]] Vec3 velocity(const Vec3& p) const {
    double rho = 0.0;
    Vec3 swirl{};
    core_frame(p, rho, swirl);
    return speed_at_rho(rho) * swirl;
  }

  // The outer rho where the speed falls to `speed` (beyond the peak at 1.1209 a), by bisection.
  [[nodiscard]] double outer_rho_of_speed(double speed) const {
    double lo = 1.1209 * core_radius_m, hi = 1e3 * core_radius_m;
    for (int it = 0; it < 200; ++it) {
      const double mid = 0.5 * (lo + hi);
      (speed_at_rho(mid) > speed ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
  }
};

// Samples u, v, w and speed of `ring` onto `lattice` (quantities created as needed).
inline void sample_vortex_ring(const VortexRing& ring, Lattice& lattice) {
  const LatticeGeometry& g = lattice.geometry;
  auto& u = lattice.get_or_add("u");
  auto& v = lattice.get_or_add("v");
  auto& w = lattice.get_or_add("w");
  auto& s = lattice.get_or_add("speed");
  for (int k = 0; k < g.dims[2]; ++k)
    for (int j = 0; j < g.dims[1]; ++j)
      for (int i = 0; i < g.dims[0]; ++i) {
        const auto p = g.position(i, j, k);
        const Vec3 vel = ring.velocity({p[0], p[1], p[2]});
        const std::size_t at = g.index(i, j, k);
        u[at] = static_cast<float>(vel[0]);
        v[at] = static_cast<float>(vel[1]);
        w[at] = static_cast<float>(vel[2]);
        s[at] = static_cast<float>(norm(vel));
      }
}

}  // namespace flightsim::viewer
