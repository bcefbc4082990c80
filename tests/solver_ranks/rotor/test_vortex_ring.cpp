// SPDX-License-Identifier: MIT
// Captive actuator disk in steady axial descent (issues 5 and 23; descent_case.hpp, the vortex
// ring scheme: LU-SGS, unlimited, R / 6, steps of R / (4 v_h)): below the vortex ring state
// (0.25 v_h) the induced velocity is Castles & Gray's within 15 % and steady; inside it (0.75
// v_h) the thrust fluctuates by more than 5 % rms, as the experiments' 10-30 %. Measured
// (2026-12-24): 0.25: v_i 1.166 v_h against 1.188, rms 0.9 %; 0.75: rms 8.5 %. About 3.5
// minutes on one core; the whole sweep 0-3 v_h is test_vortex_ring_long.cpp (long).
#include "rotor/descent_case.hpp"
#include "rotor/induced_velocity_fit.hpp"

#include <gtest/gtest.h>

#include <cstdio>

namespace flightsim::solver::testing {
namespace {

TEST(ActuatorDiskDescent, SteadyBelowTheVortexRingStateFluctuatingInIt) {
  const HoverCase scheme = vortex_ring_scheme();
  const HoverResult hover = vortex_ring_hover();
  std::printf("\n  Vd/v_h  (own thrust)  v_i/v_h  measured  rms(T)/T\n");
  std::vector<DescentAgainstMeasurement> rows;
  for (const double ratio : {0.25, 0.75}) {
    const auto m = against_measurement(descend(ratio, hover.v_h, scheme), hover.v_h);
    std::printf("  %5.2f   %6.3f       %7.4f  %8.4f  %8.4f\n", ratio, m.effective_ratio, m.induced_over_v_h,
                axial_induced_velocity(m.effective_ratio), m.rms_over_thrust);
    rows.push_back(m);
  }
  EXPECT_NEAR(rows[0].induced_over_v_h / axial_induced_velocity(rows[0].effective_ratio), 1.0, 0.15);
  EXPECT_LT(rows[0].rms_over_thrust, 0.02);
  EXPECT_GT(rows[1].rms_over_thrust, 0.05);
  EXPECT_GT(rows[1].rms_over_thrust, 4.0 * rows[0].rms_over_thrust);
}

}  // namespace
}  // namespace flightsim::solver::testing
