// SPDX-License-Identifier: MIT
#pragma once
// Ghost states for physical boundaries; the face flux is then the same Roe flux as inside.
#include "numerics/euler_flux.hpp"

#include <algorithm>
#include <cmath>

namespace flightsim::solver {

// Slip wall moving with normal speed vn_grid: mirror the velocity relative to the wall,
//   u_g = u - 2 (u·n - vn_grid) n, same rho and p; the Roe flux then carries no mass.
constexpr Primitive slip_wall_ghost(const Primitive& inside, const FaceFrame& face) noexcept {
  const double ur = inside.u * face.n.x + inside.v * face.n.y + inside.w * face.n.z - face.vn_grid;
  return {inside.rho, inside.u - 2.0 * ur * face.n.x, inside.v - 2.0 * ur * face.n.y,
          inside.w - 2.0 * ur * face.n.z, inside.p};
}

// Far field from the Riemann invariants normal to the (moving) face,
//   R+ = ur_i + 2 c_i/(gamma-1) (outgoing, from inside), R- = ur_inf - 2 c_inf/(gamma-1) (incoming),
// ur = u·n - vn_grid; entropy and tangential velocity taken upwind (free stream on inflow).
// Supersonic inflow takes the free stream, supersonic outflow the inside state.
inline Primitive farfield_ghost(const Primitive& inside, const Primitive& freestream, const FaceFrame& face,
                                const GasParams& gas) noexcept {
  const Vec3& n = face.n;
  const double g1 = gas.gamma - 1.0;
  const double c_i = std::sqrt(gas.gamma * inside.p / inside.rho);
  const double c_inf = std::sqrt(gas.gamma * freestream.p / freestream.rho);
  const double ur_i = dot(velocity(inside), n) - face.vn_grid;
  const double ur_inf = dot(velocity(freestream), n) - face.vn_grid;
  if (ur_inf <= -c_inf) return freestream;  // supersonic inflow
  if (ur_i >= c_i) return inside;           // supersonic outflow
  // R+ and R- combined so that inside == free stream returns the free stream bit for bit
  // (0.5 (a + a) == a), which keeps a uniform flow exactly uniform at the far field.
  const double ur_b = 0.5 * (ur_i + ur_inf) + (c_i - c_inf) / g1;
  const double c_b = 0.5 * (c_i + c_inf) + 0.25 * g1 * (ur_i - ur_inf);
  // Entropy and tangential velocity from upwind: the free stream on inflow, the inside on
  // outflow, blended across |ur_b| < band c_b. A hard switch at ur_b = 0 lets faces with
  // tangential flow (still air, side faces) flip at every iteration, and the inner iterations
  // then stall at a residual drop of about 0.1 (tests/solver_ranks/time/test_lusgs.cpp).
  constexpr double band = 0.05;
  const double t = std::clamp(0.5 - 0.5 * ur_b / (band * c_b), 0.0, 1.0);
  const double w = t * t * (3.0 - 2.0 * t);  // smoothstep: 1 on inflow, 0 on outflow
  auto upwind = [&](double from_inside, double from_inf) { return from_inside + w * (from_inf - from_inside); };
  const Primitive up{upwind(inside.rho, freestream.rho), upwind(inside.u, freestream.u), upwind(inside.v, freestream.v),
                     upwind(inside.w, freestream.w), upwind(inside.p, freestream.p)};
  const double ur_up = upwind(ur_i, ur_inf);
  const double c_up = std::sqrt(gas.gamma * up.p / up.rho);
  const Vec3 u_b = velocity(up) + (ur_b - ur_up) * n;
  // Isentropic from the upwind state: rho ~ c^(2/(gamma-1)), p ~ c^(2 gamma/(gamma-1)).
  const double ratio = c_b / c_up;
  return {up.rho * std::pow(ratio, 2.0 / g1), u_b.x, u_b.y, u_b.z, up.p * std::pow(ratio, 2.0 * gas.gamma / g1)};
}

}  // namespace flightsim::solver
