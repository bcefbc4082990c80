// SPDX-License-Identifier: MIT
// Actuator disk in hover against momentum theory (issue 5).
#include "rotor/hover_case.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>

namespace flightsim::solver::testing {
namespace {

TEST(ActuatorDiskHover, InducedVelocityFollowsMomentumTheory) {
  const int calls = std::getenv("HOVER_CALLS") ? std::atoi(std::getenv("HOVER_CALLS")) : 150;
  HoverCase c{.calls = calls};
  if (const char* n = std::getenv("HOVER_N")) c.cells_per_radius = std::atoi(n), c.radial_stations = std::atoi(n) * 85 / 100;
  if (std::getenv("HOVER_UNLIMITED")) c.reconstruction = Reconstruction::unlimited;
  const HoverResult r = run_hover(c);
  std::printf("cells %u\n", hover_mesh(c.cells_per_radius).n_owned);
  for (std::size_t k = 0; k < r.thrust_history.size(); k += 10) std::printf("call %zu thrust %.6f\n", k, r.thrust_history[k]);
  std::printf("thrust %.6f v_h %.5f mean inflow %.5f (ratio %.4f) wake %.5f (ratio %.4f)\n", r.load.thrust, r.v_h,
              r.load.mean_inflow, r.load.mean_inflow / r.v_h, r.wake_speed, r.wake_speed / r.v_h);
  EXPECT_NEAR(r.load.mean_inflow / r.v_h, 1.0, 0.05);
}

}  // namespace
}  // namespace flightsim::solver::testing
