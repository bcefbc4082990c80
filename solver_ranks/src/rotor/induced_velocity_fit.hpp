// SPDX-License-Identifier: MIT
#pragma once
// The induced velocity of a rotor in axial flight over its hover value v_h = sqrt(T / (2 rho A)),
// against the descent ratio V_d / v_h (positive descending): momentum theory where it holds
// (climb, hover, and the windmill-brake state beyond 2 v_h), and between 0 and 2 v_h, where it
// has no solution (vortex-ring and turbulent-wake states), Leishman's quartic fit of Castles &
// Gray's measurements (NACA TN-2474, 1951; J. G. Leishman, Principles of Helicopter
// Aerodynamics, 2nd ed., section 2.14.2): k + k1 x + k2 x^2 + k3 x^3 + k4 x^4 with x = -V_d / v_h,
// k = 1.15, k1 = -1.125, k2 = -1.372, k3 = -1.718, k4 = -0.655. The fit's hover value 1.15 is the
// measured induced-power factor kappa (v_i from the power), where momentum theory has 1; an
// actuator disk's area-mean inflow is a momentum inflow, so it is put against the fit over kappa.
// Header-only kernel.
#include <cmath>

namespace flightsim::solver {

[[nodiscard]] constexpr double leishman_kappa() noexcept { return 1.15; }

// Leishman's fit as published, for 0 < V_d / v_h < 2: v_i from the measured power (1.15 in hover).
[[nodiscard]] inline double leishman_fit(double descent_ratio) noexcept {
  const double x = -descent_ratio;
  return leishman_kappa() + x * (-1.125 + x * (-1.372 + x * (-1.718 + x * -0.655)));
}

// The induced velocity a momentum (area-mean) inflow should have: momentum theory in climb,
// hover and beyond 2 v_h, and between them the fit over its hover value kappa, which joins
// momentum theory at both ends (1 at 0, 1.02 at 2 v_h against 1).
[[nodiscard]] inline double axial_induced_velocity(double descent_ratio) noexcept {
  const double x = -descent_ratio;  // V_c / v_h: climb positive
  if (x >= 0.0) return -0.5 * x + std::sqrt(0.25 * x * x + 1.0);   // climb and hover
  if (x <= -2.0) return -0.5 * x - std::sqrt(0.25 * x * x - 1.0);  // windmill-brake state
  return leishman_fit(descent_ratio) / leishman_kappa();
}

}  // namespace flightsim::solver
