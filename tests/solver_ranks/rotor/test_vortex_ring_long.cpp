// SPDX-License-Identifier: MIT
// The whole descent table of issue 5 (descent_case.hpp), 0 to 1.0 v_h: the vortex-ring state's
// fluctuation at 0.7 and the thrust lost from 0.3 on. Measured:
//   Vd/v_h 0: T/T_h 1.014, rms 0.0014; 0.3: 1.061, 0.0018; 0.7: 0.659, 0.0046; 1.0: 0.546, 0.0031.
// About 25 minutes on one core: labelled long.
#include "rotor/descent_case.hpp"

#include <gtest/gtest.h>

#include <cstdio>

namespace flightsim::solver::testing {
namespace {

TEST(ActuatorDiskDescentLong, ThrustIsLostIntoTheVortexRingState) {
  const HoverResult hover = run_hover(HoverCase{.calls = 150});
  std::vector<DescentRow> rows;
  for (const double ratio : {0.0, 0.3, 0.7, 1.0}) rows.push_back(descend(ratio, hover.v_h));
  std::printf("\n  Vd/v_h   T/T_hover   rms(T)/T_hover\n");
  for (const DescentRow& r : rows)
    std::printf("  %5.2f   %9.4f   %14.5f\n", r.ratio, r.mean / hover.load.thrust, r.rms / hover.load.thrust);
  EXPECT_GT(rows[2].rms, 2.0 * rows[0].rms);
  EXPECT_GT(rows[2].rms, 2.0 * rows[1].rms);
  EXPECT_LT(rows[2].mean, 0.8 * rows[1].mean);  // thrust lost at 0.7 and 1.0
  EXPECT_LT(rows[3].mean, 0.8 * rows[1].mean);
}

}  // namespace
}  // namespace flightsim::solver::testing
