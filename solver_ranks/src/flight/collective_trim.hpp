// SPDX-License-Identifier: MIT
#pragma once
// A captive trim by collective (flightsim_spin --trim-thrust-n): each step a rotor's collective
// moves by a fraction `gain` of the thrust error over the thrust's slope with collective, an
// integral law whose time constant is 1 / gain steps (the slope from blade-element theory
// need only be of the right size). Kept within [min_rad, max_rad].
#include <algorithm>

namespace flightsim::solver {

struct CollectiveTrim {
  double target_n = 0.0;
  double slope_n_per_rad = 1.0;  // dT / d theta, > 0
  double gain = 0.1;             // per step
  double min_rad = -0.35, max_rad = 0.6;

  [[nodiscard]] double next(double collective_rad, double thrust_n) const noexcept {
    return std::clamp(collective_rad + gain * (target_n - thrust_n) / slope_n_per_rad, min_rad, max_rad);
  }
};

}  // namespace flightsim::solver
