// SPDX-License-Identifier: MIT
// Captive actuator disk in hover (issue 5): induced velocity against momentum theory, far
// wake and reversed rotation. Steady states on a 43 k hexahedra box with R / 6 cells at the
// disk (1.5 min on one core for the hover). One test, so that ctest's one process per test
// computes the hover once. Thrust against rpm squared is test_hover_long.cpp (long).
#include "rotor/hover_case.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>

namespace flightsim::solver::testing {
namespace {

const HoverResult& hover() {
  static const HoverResult r = run_hover(HoverCase{.calls = 300});
  return r;
}

// The test rotor has a near-ideal twist (-40 degrees, linear), so its inflow is nearly uniform,
// as momentum theory's v_h assumes, and its force is spread over three cell layers (R / 2), as
// flights spread theirs over the rotor zone's prism layers. Measured: 1.030 v_h at the disk
// after 150 disk evaluations, 1.013 after 300, 1.014 after 600 (converged); wake peak 2.0 v_h.
// The force in one cell layer gives 1.10 v_h; a uniformly loaded disk 1.08 in one layer and
// 1.03 in three (the pressure jump across a single layer is under-resolved). A tip-loaded rotor
// (twist -10 degrees) gives 1.15 in three layers, 1.23 in one, where annular momentum theory
// predicts about 0.95: its slipstream edge, which carries most of the thrust, is smeared over
// the outer cells (solver_ranks/README.md).
TEST(ActuatorDiskHover, MomentumTheoryRpmSquaredAndReversedRotation) {
  const HoverResult& r = hover();
  const double ratio = r.load.mean_inflow / r.v_h, wake = r.wake_peak / r.v_h;
  std::printf("thrust %.6f (solver units), v_h %.5f, mean inflow at the disk %.5f = %.3f v_h, wake peak %.5f = %.3f v_h\n",
              r.load.thrust, r.v_h, r.load.mean_inflow, ratio, r.wake_peak, wake);
  RecordProperty("inflow_over_v_h", std::to_string(ratio));
  RecordProperty("wake_peak_over_v_h", std::to_string(wake));
  EXPECT_NEAR(ratio, 1.0, 0.05);
  EXPECT_NEAR(wake, 2.0, 0.2);

  // Reversed rotation: negative thrust (the octorotor study, Fig. 14), the air blown upwards.
  const HoverResult rev = run_hover(HoverCase{.tip_mach = -0.6, .calls = 60});
  std::printf("reversed: thrust %.6f (hover %.6f), mean inflow %.5f\n", rev.load.thrust, hover().load.thrust,
              rev.load.mean_inflow);
  EXPECT_LT(rev.load.thrust, -0.1 * hover().load.thrust);
  EXPECT_LT(rev.load.mean_inflow, 0.0);  // the air goes up through the disk
}

}  // namespace
}  // namespace flightsim::solver::testing
