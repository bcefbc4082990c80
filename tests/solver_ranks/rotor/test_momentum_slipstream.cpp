// SPDX-License-Identifier: MIT
// The momentum-theory slipstream that starts resolved rotors: v_i at the disk, 2 v_i far
// below, nothing far above or outside the tube, against the thrust axis, and the disk's mass
// flux carried by every cross-section of the tube.
#include "rotor/momentum_slipstream.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace fs = flightsim::solver;

namespace {

// Tilted axis, hub off the origin: nothing may depend on the frame.
fs::MomentumSlipstream tilted() {
  const flightsim::Vec3 a{0.3, 0.9, -0.2};
  return {.hub = {1.0, -2.0, 0.5}, .axis = (1.0 / flightsim::norm(a)) * a, .radius = 0.8, .induced = 0.03};
}

// Any unit vector normal to the axis.
flightsim::Vec3 normal_to(const flightsim::Vec3& e) {
  const flightsim::Vec3 t = std::abs(e.x) < 0.9 ? flightsim::Vec3{1.0, 0.0, 0.0} : flightsim::Vec3{0.0, 1.0, 0.0};
  const flightsim::Vec3 n = t - dot(t, e) * e;
  return (1.0 / flightsim::norm(n)) * n;
}

}  // namespace

TEST(MomentumSlipstream, InducedAtTheDiskTwiceFarBelowNoneAboveOrOutside) {
  const fs::MomentumSlipstream s = tilted();
  const flightsim::Vec3 at_disk = fs::slipstream_velocity(s, s.hub);
  EXPECT_NEAR(dot(at_disk, s.axis), -s.induced, 1e-15);
  EXPECT_NEAR(flightsim::norm(at_disk - dot(at_disk, s.axis) * s.axis), 0.0, 1e-15);  // along the axis
  EXPECT_NEAR(dot(fs::slipstream_velocity(s, s.hub + (-1e3 * s.radius) * s.axis), s.axis), -2.0 * s.induced,
              1e-6 * s.induced);
  EXPECT_LT(flightsim::norm(fs::slipstream_velocity(s, s.hub + (1e2 * s.radius) * s.axis)), 1e-4 * s.induced);
  const flightsim::Vec3 n = normal_to(s.axis);
  EXPECT_LT(flightsim::norm(fs::slipstream_velocity(s, s.hub + (1.5 * s.radius) * n)), 1e-3 * s.induced);
  EXPECT_NEAR(fs::slipstream_tube_radius(s, 0.0), s.radius, 1e-15);
  EXPECT_NEAR(fs::slipstream_tube_radius(s, -1e4 * s.radius), s.radius / std::sqrt(2.0), 1e-6 * s.radius);
}

TEST(MomentumSlipstream, EveryCrossSectionCarriesTheDisksMassFlux) {
  const fs::MomentumSlipstream s = tilted();
  const flightsim::Vec3 n = normal_to(s.axis);
  const double disk_flux = std::numbers::pi * s.radius * s.radius * s.induced;
  for (const double a : {0.6, 0.2, 0.0, -0.4, -1.6, -6.4}) {
    // Integrate -w over the plane at a, in rings (the field is axisymmetric).
    const int rings = 4000;
    const double r_max = 3.0 * s.radius, dr = r_max / rings;
    double flux = 0.0;
    for (int k = 0; k < rings; ++k) {
      const double r = (k + 0.5) * dr;
      const flightsim::Vec3 x = s.hub + a * s.axis + r * n;
      flux += -dot(fs::slipstream_velocity(s, x), s.axis) * 2.0 * std::numbers::pi * r * dr;
    }
    EXPECT_NEAR(flux / disk_flux, 1.0, 5e-3) << "a = " << a;  // the edge smoothed over 5 % R: 0.4 % at r_s = R / sqrt 2
  }
}
