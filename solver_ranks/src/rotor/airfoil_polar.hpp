// SPDX-License-Identifier: MIT
#pragma once
// Lift and drag coefficients of a blade section against angle of attack over the full circle
// (reverse flow and post-stall included), linearly interpolated. A kernel: no I/O (the CSV
// reader is polar_file.hpp).
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

namespace flightsim::solver {

struct SectionCoefficients {
  double cl = 0.0, cd = 0.0;
};

struct AirfoilPolar {
  std::string name;
  std::vector<double> alpha_rad;  // strictly increasing, from -pi to pi
  std::vector<double> cl, cd;

  // alpha in radians, any value (wrapped onto [-pi, pi]).
  [[nodiscard]] SectionCoefficients at(double alpha) const noexcept {
    constexpr double pi = std::numbers::pi;
    alpha = std::remainder(alpha, 2.0 * pi);  // [-pi, pi]
    std::size_t lo = 0, hi = alpha_rad.size() - 1;
    if (alpha <= alpha_rad[lo]) return {cl[lo], cd[lo]};
    if (alpha >= alpha_rad[hi]) return {cl[hi], cd[hi]};
    while (hi - lo > 1) {  // bisection: tables are a few hundred rows
      const std::size_t mid = (lo + hi) / 2;
      (alpha_rad[mid] <= alpha ? lo : hi) = mid;
    }
    const double t = (alpha - alpha_rad[lo]) / (alpha_rad[hi] - alpha_rad[lo]);
    return {cl[lo] + t * (cl[hi] - cl[lo]), cd[lo] + t * (cd[hi] - cd[lo])};
  }
};

}  // namespace flightsim::solver
