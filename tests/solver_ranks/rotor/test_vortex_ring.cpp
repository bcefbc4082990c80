// SPDX-License-Identifier: MIT
// Captive rotor in steady axial descent (issue 5): mean thrust and its fluctuation at descent
// ratios Vd / v_h = 0, 0.3, 0.7, 1.0, time-accurate (dual time) from still air. A step of 4 time
// units (L / c_inf; about R / (4 v_h), 50 steps of the flight's 20 ms for the SD-03 rotor) and
// 480 steps: 110 R / v_h, long enough that the start-up has gone (at 0.3 it takes about 300
// steps) and the statistics over the last 180 steps see the flow as it stays. The vortex-ring
// state shows as lost thrust and a fluctuation at 0.7 well above those at 0 and 0.3. Measured:
//   Vd/v_h 0: T/T_h 1.014, rms 0.0014; 0.3: 1.061, 0.0018; 0.7: 0.659, 0.0046; 1.0: 0.546, 0.0031.
// The fluctuation is small beside experiments' 10-30 %: on R / 6 cells the ring's unsteadiness
// is damped (solver_ranks/README.md). 15 minutes on one core.
#include "rotor/hover_case.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numeric>

namespace flightsim::solver::testing {
namespace {

struct Row {
  double ratio, mean, rms;
};

Row descend(double ratio, double v_h) {
  HoverCase c;
  c.descent = ratio * v_h;
  c.dt = 4.0;          // time units L / c_inf: about R / (4 v_h)
  c.inner = 8;
  c.calls = 480;       // 1920 time units, about 110 R / v_h
  const HoverResult r = run_hover(c);
  const auto& h = r.thrust_history;
  const std::size_t from = 300;  // after the start-up
  const double n = static_cast<double>(h.size() - from);
  const double mean = std::accumulate(h.begin() + from, h.end(), 0.0) / n;
  double var = 0.0;
  for (std::size_t k = from; k < h.size(); ++k) var += (h[k] - mean) * (h[k] - mean);
  return {ratio, mean, std::sqrt(var / n)};
}

TEST(ActuatorDiskDescent, VortexRingStateFluctuates) {
  const HoverResult hover = run_hover(HoverCase{.calls = 150});
  std::vector<Row> rows;
  for (const double ratio : {0.0, 0.3, 0.7, 1.0}) rows.push_back(descend(ratio, hover.v_h));
  std::printf("\n  Vd/v_h   T/T_hover   rms(T)/T_hover\n");
  for (const Row& r : rows)
    std::printf("  %5.2f   %9.4f   %14.5f\n", r.ratio, r.mean / hover.load.thrust, r.rms / hover.load.thrust);
  EXPECT_GT(rows[2].rms, 2.0 * rows[0].rms);
  EXPECT_GT(rows[2].rms, 2.0 * rows[1].rms);
}

}  // namespace
}  // namespace flightsim::solver::testing
