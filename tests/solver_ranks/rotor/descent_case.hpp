// SPDX-License-Identifier: MIT
#pragma once
// A captive actuator disk in steady axial descent from still air (issue 5), time-accurate: a
// step of 4 time units (L / c_inf; about R / (4 v_h), 50 steps of the flight's 20 ms for the
// SD-03 rotor) and 480 steps, 110 R / v_h: long enough that the start-up has gone (at 0.3 it
// takes about 300 steps) and the statistics over the last 180 steps see the flow as it stays.
// About 5 minutes on one core per descent ratio.
#include "rotor/hover_case.hpp"

#include <cmath>
#include <numeric>

namespace flightsim::solver::testing {

struct DescentRow {
  double ratio, mean, rms;  // Vd / v_h; mean thrust and its rms fluctuation (solver units)
};

inline DescentRow descend(double ratio, double v_h) {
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

}  // namespace flightsim::solver::testing
