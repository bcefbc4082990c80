// SPDX-License-Identifier: MIT
#pragma once
// Blade-element section loads (a kernel: plain numbers in, numbers out). The section sees the
// air at u_t along the blade's motion (from the leading edge when the rotor turns forwards)
// and u_p through the disk against the thrust axis (inflow: positive in hover):
//   phi = atan2(u_p, u_t), alpha = theta - phi, q = rho (u_t^2 + u_p^2) / 2,
//   lift q c cl normal to the relative wind, drag q c cd along it.
// Reversed rotation (u_t < 0) meets the trailing edge first: alpha is then near ±180° and the
// polar's reverse-flow branch gives the (negative) thrust.
#include "rotor/airfoil_polar.hpp"

#include <cmath>
#include <numbers>

namespace flightsim::solver {

// Force per unit span on one blade, in the section's axes.
struct SectionLoad {
  double axial = 0.0;       // along the thrust axis
  double tangential = 0.0;  // along the blade's forward motion (negative: drag torque)
  double phi = 0.0;         // inflow angle
  double alpha = 0.0;
};

inline SectionLoad section_load(double rho, double u_t, double u_p, double theta, double chord,
                                const AirfoilPolar& polar) noexcept {
  const double speed2 = u_t * u_t + u_p * u_p;
  if (!(speed2 > 0.0)) return {};
  const double speed = std::sqrt(speed2);
  SectionLoad s;
  s.phi = std::atan2(u_p, u_t);
  s.alpha = std::remainder(theta - s.phi, 2.0 * std::numbers::pi);
  const SectionCoefficients c = polar.at(s.alpha);
  const double q_c = 0.5 * rho * speed2 * chord;
  const double lift = q_c * c.cl, drag = q_c * c.cd;
  // Relative wind -(u_t, u_p)/speed; lift is it turned by -90°: (-u_p, u_t)/speed.
  s.axial = (lift * u_t - drag * u_p) / speed;
  s.tangential = (-lift * u_p - drag * u_t) / speed;
  return s;
}

// Prandtl's tip-loss factor F = 2/pi acos(exp(-B (R - r) / (2 r |sin phi|))), 1 where undefined.
inline double prandtl_tip_loss(int blades, double r_over_R, double phi) noexcept {
  const double s = std::abs(std::sin(phi));
  if (!(s > 1e-6) || !(r_over_R > 0.0) || r_over_R >= 1.0) return r_over_R >= 1.0 ? 0.0 : 1.0;
  const double f = 0.5 * blades * (1.0 - r_over_R) / (r_over_R * s);
  return 2.0 / std::numbers::pi * std::acos(std::exp(-f));
}

}  // namespace flightsim::solver
