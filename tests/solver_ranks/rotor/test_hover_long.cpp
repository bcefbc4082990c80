// SPDX-License-Identifier: MIT
// Captive actuator disk in hover (issue 5): thrust goes with rpm squared at fixed collective
// (the flow is self-similar up to Mach effects). Two steady states on the hover box of
// test_hover.cpp (about 4 min on one core): labelled long.
#include "rotor/hover_case.hpp"

#include <gtest/gtest.h>

#include <cstdio>

namespace flightsim::solver::testing {
namespace {

// Pseudo-time to the steady state grows as the flow slows: 0.7 x the rpm gets 1 / 0.7 x the
// disk evaluations (with 150 and 150 the ratio was 0.978, still converging; 600 and 900 give
// 0.997).
TEST(ActuatorDiskHoverLong, ThrustGoesWithRpmSquared) {
  const HoverResult r = run_hover(HoverCase{.calls = 300});
  const HoverResult slow = run_hover(HoverCase{.tip_mach = 0.42, .calls = 430});
  const double rpm_ratio = slow.load.thrust / r.load.thrust / (0.7 * 0.7);
  std::printf("T(0.7 rpm) / T(rpm) / 0.49 = %.4f\n", rpm_ratio);
  RecordProperty("thrust_ratio_over_rpm_squared", std::to_string(rpm_ratio));
  EXPECT_NEAR(rpm_ratio, 1.0, 0.02);
}

}  // namespace
}  // namespace flightsim::solver::testing
