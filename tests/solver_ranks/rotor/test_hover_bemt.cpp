// SPDX-License-Identifier: MIT
// Hover BEMT against its closed form: constant chord, constant pitch, lift a alpha, no drag,
// no tip loss and small angles give lambda(x) = (sigma a / 16) (sqrt(1 + 32 theta x / (sigma a)) - 1)
// (e.g. Leishman, Principles of Helicopter Aerodynamics, 2nd ed., eq. 3.64 with F = 1).
#include "rotor/hover_bemt.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace fs = flightsim::solver;

TEST(HoverBemt, InflowMatchesTheClosedFormForLinearLiftAndSmallAngles) {
  // A thin-airfoil polar, cl = 2 pi alpha, cd = 0, over +-30 degrees (the test stays within).
  fs::AirfoilPolar polar;
  for (int k = -60; k <= 60; ++k) {
    const double a = k * std::numbers::pi / 360.0;
    polar.alpha_rad.push_back(a), polar.cl.push_back(2.0 * std::numbers::pi * a), polar.cd.push_back(0.0);
  }
  const double theta = 4.0 * std::numbers::pi / 180.0;  // small: tan(phi) ~ phi to 1e-4
  const fs::HoverRotor rotor{.blades = 4, .radius = 1.0, .root_cutout = 0.0, .root_chord = 0.06, .tip_chord = 0.06,
                             .collective = theta, .twist = 0.0, .polar = &polar};
  const double omega = 1.0, rho = 1.0;
  const fs::HoverBemt b = fs::hover_bemt(rotor, rho, omega, 200, false);
  const double sigma = 4 * 0.06 / std::numbers::pi, a = 2.0 * std::numbers::pi;
  double worst = 0.0, ct = 0.0;
  for (std::size_t k = 0; k < b.r.size(); ++k) {
    const double x = b.r[k];
    const double lambda = sigma * a / 16.0 * (std::sqrt(1.0 + 32.0 * theta * x / (sigma * a)) - 1.0);
    worst = std::max(worst, std::abs(b.inflow[k] - lambda) / lambda);
    ct += 4.0 * lambda * lambda * x * (1.0 / 200.0);  // dC_T = 4 lambda^2 x dx
  }
  const double ct_bemt = b.thrust / (rho * std::numbers::pi * omega * omega);
  std::printf("BEMT vs closed form: inflow worst %.2e (relative), C_T %.6f vs %.6f\n", worst, ct_bemt, ct);
  EXPECT_LT(worst, 2e-3);  // the small-angle approximations of the closed form
  EXPECT_NEAR(ct_bemt, ct, 2e-3 * ct);
}

TEST(HoverBemt, TipLossLowersTheThrust) {
  fs::AirfoilPolar polar;
  for (int k = -60; k <= 60; ++k) {
    const double a = k * std::numbers::pi / 360.0;
    polar.alpha_rad.push_back(a), polar.cl.push_back(2.0 * std::numbers::pi * a), polar.cd.push_back(0.01);
  }
  const fs::HoverRotor rotor{.blades = 3, .radius = 0.8, .root_cutout = 0.15, .root_chord = 0.1, .tip_chord = 0.05,
                             .collective = 0.18, .twist = -0.17, .polar = &polar};
  const auto with = fs::hover_bemt(rotor, 1.2, 200.0, 60, true), without = fs::hover_bemt(rotor, 1.2, 200.0, 60, false);
  EXPECT_LT(with.thrust, without.thrust);
  EXPECT_GT(with.thrust, 0.85 * without.thrust);
  EXPECT_GT(with.torque, 0.0);
}
