// SPDX-License-Identifier: MIT
// Captive rotor in steady axial descent (issue 5): the vortex-ring state shows as a thrust
// fluctuation at Vd / v_h = 0.7 well above that in hover (descent_case.hpp). Measured:
//   Vd/v_h 0: T/T_h 1.014, rms 0.0014; 0.7: 0.659, 0.0046.
// The fluctuation is small beside experiments' 10-30 %: on R / 6 cells the ring's unsteadiness
// is damped (solver_ranks/README.md). The whole table, with 0.3 and 1.0, is
// test_vortex_ring_long.cpp (long).
#include "rotor/descent_case.hpp"

#include <gtest/gtest.h>

#include <cstdio>

namespace flightsim::solver::testing {
namespace {

TEST(ActuatorDiskDescent, VortexRingStateFluctuates) {
  const HoverResult hover = run_hover(HoverCase{.calls = 150});
  std::vector<DescentRow> rows;
  for (const double ratio : {0.0, 0.7}) rows.push_back(descend(ratio, hover.v_h));
  std::printf("\n  Vd/v_h   T/T_hover   rms(T)/T_hover\n");
  for (const DescentRow& r : rows)
    std::printf("  %5.2f   %9.4f   %14.5f\n", r.ratio, r.mean / hover.load.thrust, r.rms / hover.load.thrust);
  EXPECT_GT(rows[1].rms, 2.0 * rows[0].rms);
  EXPECT_LT(rows[1].mean, 0.8 * rows[0].mean);  // and thrust lost
}

}  // namespace
}  // namespace flightsim::solver::testing
