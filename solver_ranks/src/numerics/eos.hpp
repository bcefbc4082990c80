// SPDX-License-Identifier: MIT
#pragma once
// Ideal gas: p = (gamma - 1) (rho E - rho |u|^2 / 2), c^2 = gamma p / rho (reference 000, eq. 3).
#include "geometry/vec3.hpp"

#include <cmath>

namespace flightsim::solver {

struct Primitive {
  double rho, u, v, w, p;
};
struct Conserved {
  double rho, rho_u, rho_v, rho_w, rho_E;
};
struct GasParams {
  double gamma = 1.4;
};

constexpr Vec3 velocity(const Primitive& q) noexcept { return {q.u, q.v, q.w}; }

// A state the fluxes can take: positive density and pressure (NaN fails too).
constexpr bool admissible(const Primitive& q) noexcept { return q.rho > 0.0 && q.p > 0.0; }

constexpr Conserved to_conserved(const Primitive& q, const GasParams& gas) noexcept {
  const double kinetic = 0.5 * q.rho * (q.u * q.u + q.v * q.v + q.w * q.w);
  return {q.rho, q.rho * q.u, q.rho * q.v, q.rho * q.w, q.p / (gas.gamma - 1.0) + kinetic};
}

constexpr Primitive to_primitive(const Conserved& q, const GasParams& gas) noexcept {
  const double inv_rho = 1.0 / q.rho;
  const double u = q.rho_u * inv_rho, v = q.rho_v * inv_rho, w = q.rho_w * inv_rho;
  const double p = (gas.gamma - 1.0) * (q.rho_E - 0.5 * q.rho * (u * u + v * v + w * w));
  return {q.rho, u, v, w, p};
}

inline double sound_speed(const Primitive& q, const GasParams& gas) noexcept {
  return std::sqrt(gas.gamma * q.p / q.rho);
}

// Total specific enthalpy H = (rho E + p) / rho.
constexpr double total_enthalpy(const Primitive& q, const GasParams& gas) noexcept {
  return gas.gamma / (gas.gamma - 1.0) * q.p / q.rho + 0.5 * (q.u * q.u + q.v * q.v + q.w * q.w);
}

constexpr Conserved operator+(const Conserved& a, const Conserved& b) noexcept {
  return {a.rho + b.rho, a.rho_u + b.rho_u, a.rho_v + b.rho_v, a.rho_w + b.rho_w, a.rho_E + b.rho_E};
}
constexpr Conserved operator-(const Conserved& a, const Conserved& b) noexcept {
  return {a.rho - b.rho, a.rho_u - b.rho_u, a.rho_v - b.rho_v, a.rho_w - b.rho_w, a.rho_E - b.rho_E};
}
constexpr Conserved operator*(double s, const Conserved& a) noexcept {
  return {s * a.rho, s * a.rho_u, s * a.rho_v, s * a.rho_w, s * a.rho_E};
}

}  // namespace flightsim::solver
