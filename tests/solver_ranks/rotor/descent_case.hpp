// SPDX-License-Identifier: MIT
#pragma once
// A captive actuator disk in steady axial descent from still air (issue 5), time-accurate: by
// default a step of 4 time units (L / c_inf; about R / (4 v_h), 50 steps of the flight's 20 ms
// for the SD-03 rotor) and 480 steps, 110 R / v_h: long enough that the start-up has gone (at
// 0.3 it takes about 300 steps) and the statistics over the last 180 steps see the flow as it
// stays. At R / 6 on one core about 5 minutes per descent ratio with two-stage RK, 90 s with
// the vortex ring scheme below.
#include "rotor/hover_case.hpp"

#include <cmath>
#include <numbers>
#include <numeric>

namespace flightsim::solver::testing {

struct DescentRow {
  double ratio, mean, rms;         // Vd / v_h; mean thrust and its rms fluctuation (solver units)
  double mean_induced = 0.0;       // mean induced velocity through the disk: inflow u_p + V_d
  double rms_inflow = 0.0;         // rms fluctuation of the disk's mean inflow
};

struct DescentStatistics {
  double dt = 4.0;          // time units L / c_inf: about R / (4 v_h)
  int steps = 480;          // 1920 time units, about 110 R / v_h
  int from = 300;           // steps left out: the start-up
  int inner = 8;
};

// The scheme that lets the vortex ring state fluctuate (issue 23, solver_ranks/README.md
// "Actuator disks"): LU-SGS inner iterations (8 converge a step of 4 time units; two-stage RK's
// 8 do not, and their lag damps the ring to 0.5 % rms) and unlimited reconstruction (smooth
// flow on hexahedra; Barth-Jespersen clips the ring's vortex core: 2.5 % rms at 0.7 v_h).
inline HoverCase vortex_ring_scheme() {
  HoverCase c;
  c.inner_scheme = InnerScheme::lusgs;
  c.cfl = DualTimeParams::lusgs_default_cfl;
  c.reconstruction = Reconstruction::unlimited;
  return c;
}

// The steady hover of that scheme, whose thrust gives v_h.
inline HoverResult vortex_ring_hover() {
  HoverCase c = vortex_ring_scheme();
  c.calls = 150;
  return run_hover(c);
}

// What a descent at V_d / v_h = ratio gives against Castles & Gray: v_h and the descent ratio
// of the run's own mean thrust, as their measurements are put.
struct DescentAgainstMeasurement {
  double effective_ratio, induced_over_v_h, rms_over_thrust;
  double v_h;  // of the run's own mean thrust (solver units)
};

inline DescentAgainstMeasurement against_measurement(const DescentRow& r, double hover_v_h) {
  const double v_h = std::sqrt(r.mean / (2.0 * std::numbers::pi));  // A = pi R^2, R = 1, rho 1
  return {r.ratio * hover_v_h / v_h, r.mean_induced / v_h, r.rms / r.mean, v_h};
}

inline DescentRow descend(double ratio, double v_h, HoverCase c = {}, const DescentStatistics& s = {}) {
  c.descent = ratio * v_h;
  c.dt = s.dt;
  c.inner = s.inner;
  c.calls = s.steps;
  const HoverResult r = run_hover(c);
  const auto stats = [&](const std::vector<double>& h) {
    const auto from = h.begin() + s.from;
    const double n = static_cast<double>(h.end() - from);
    const double mean = std::accumulate(from, h.end(), 0.0) / n;
    double var = 0.0;
    for (auto it = from; it != h.end(); ++it) var += (*it - mean) * (*it - mean);
    return std::pair{mean, std::sqrt(var / n)};
  };
  const auto [mean, rms] = stats(r.thrust_history);
  const auto [inflow, inflow_rms] = stats(r.inflow_history);
  return {ratio, mean, rms, inflow + c.descent, inflow_rms};
}

}  // namespace flightsim::solver::testing
