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

TEST(SolverBus, RotorCommandsAreMatchedByNameAndAnUnnamedRotorKeepsItsHoverCommand) {
  flightsim::scenario::Aircraft aircraft;
  // Built whole (GCC 12 warns falsely, -Wrestrict, on assigning a short literal to a name).
  aircraft.rotors = {flightsim::scenario::RotorSpec{.name = "L", .collective_rad = 0.1, .hover_rpm = 1000.0},
                     flightsim::scenario::RotorSpec{.name = "R", .collective_rad = 0.2, .hover_rpm = -1200.0}};
  flightsim::msg::RotorCmd cmd;
  flightsim::msg::RotorCommand c;
  c.rotor("R"), c.rpm(900.0), c.collective_rad(0.3), c.cyclic_lateral_rad(0.01), c.tilt_rad(1.2), c.stopped(true);
  cmd.rotors().push_back(c);
  const std::vector<fs::RotorCommand> out = fs::rotor_commands_of(cmd, aircraft);
  ASSERT_EQ(out.size(), 2u);
  EXPECT_EQ(out[0].rpm, 1000.0);
  EXPECT_EQ(out[0].collective_rad, 0.1);
  EXPECT_FALSE(out[0].stopped);
  EXPECT_EQ(out[1].rpm, 900.0);
  EXPECT_EQ(out[1].collective_rad, 0.3);
  EXPECT_EQ(out[1].cyclic_lateral_rad, 0.01);
  EXPECT_EQ(out[1].tilt_rad, 1.2);
  EXPECT_TRUE(out[1].stopped);
}
