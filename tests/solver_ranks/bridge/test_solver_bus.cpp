// SPDX-License-Identifier: MIT
// The DDS adapter's conversions: a state in SI becomes the grid pose in solver units.
#include "bridge/solver_bus.hpp"
#include "flight/body_motion.hpp"

#include <gtest/gtest.h>

namespace fs = flightsim::solver;

TEST(SolverBus, StatePositionIsScaledByTheReferenceLengthAndAttitudeKept) {
  flightsim::msg::State s;
  s.position_m().x(8.0), s.position_m().y(-2.0), s.position_m().z(1.0);
  s.attitude().w(0.5), s.attitude().x(0.5), s.attitude().y(-0.5), s.attitude().z(0.5);
  const fs::RigidPose p = fs::pose_of(fs::body_state_of(s), fs::ReferenceScales{.length_m = 4.0});
  EXPECT_DOUBLE_EQ(p.translation.x, 2.0);
  EXPECT_DOUBLE_EQ(p.translation.y, -0.5);
  EXPECT_DOUBLE_EQ(p.translation.z, 0.25);
  EXPECT_EQ(p.attitude.w, 0.5);
  EXPECT_EQ(p.attitude.y, -0.5);
  // Forces come back as F_si = F * rho c^2 L^2: 1.247 * 340.29^2 * 16 N per unit.
  EXPECT_NEAR(fs::ReferenceScales{.length_m = 4.0}.force_n(), 1.247 * 340.29 * 340.29 * 16.0, 1e-6);
}
