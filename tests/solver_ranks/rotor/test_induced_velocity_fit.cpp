// SPDX-License-Identifier: MIT
// Castles & Gray's induced velocity in axial descent (Leishman's fit) and momentum theory.
#include "rotor/induced_velocity_fit.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace flightsim::solver {
namespace {

TEST(InducedVelocityFit, IsMomentumTheoryInClimbHoverAndTheWindmillBrakeState) {
  EXPECT_EQ(axial_induced_velocity(0.0), 1.0);
  // Climb at V_c = 1.5 v_h: v_i (v_i + V_c) = v_h^2.
  const double climb = axial_induced_velocity(-1.5);
  EXPECT_NEAR(climb * (climb + 1.5), 1.0, 1e-14);
  // Descent at 3 v_h: v_i (V_d - v_i) = v_h^2 (the root below V_d / 2).
  const double windmill = axial_induced_velocity(3.0);
  EXPECT_NEAR(windmill * (3.0 - windmill), 1.0, 1e-14);
  EXPECT_LT(windmill, 1.5);
}

TEST(InducedVelocityFit, BetweenZeroAndTwoIsLeishmansQuarticOverKappa) {
  EXPECT_DOUBLE_EQ(leishman_fit(0.0), 1.15);
  // x = -1: 1.15 + 1.125 - 1.372 + 1.718 - 0.655.
  EXPECT_NEAR(leishman_fit(1.0), 1.966, 1e-12);
  EXPECT_NEAR(axial_induced_velocity(1.0), 1.966 / 1.15, 1e-12);
  // It joins momentum theory at both ends to within 2 %: 1 at hover, 1.176 / 1.15 at 2 v_h.
  EXPECT_NEAR(axial_induced_velocity(1e-9), 1.0, 1e-8);
  EXPECT_NEAR(axial_induced_velocity(2.0 - 1e-9), axial_induced_velocity(2.0), 0.025);
  // The vortex-ring state's peak: largest near 1.4-1.5 v_h, above 1.9 v_h there.
  double peak = 0.0, at = 0.0;
  for (double d = 0.0; d <= 2.0; d += 0.01)
    if (axial_induced_velocity(d) > peak) peak = axial_induced_velocity(d), at = d;
  EXPECT_NEAR(at, 1.45, 0.1);
  EXPECT_GT(peak, 1.9);
}

}  // namespace
}  // namespace flightsim::solver
