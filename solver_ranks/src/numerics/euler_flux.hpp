// SPDX-License-Identifier: MIT
#pragma once
// Physical Euler flux through a moving face, ALE form (reference 000, eq. 4):
//   F(q)·n - vn_grid q = [rho ur, rho u ur + p n, rho E ur + p un],  un = u·n, ur = un - vn_grid.
#include "numerics/eos.hpp"

namespace flightsim::solver {

// n: unit normal, out of the owner; vn_grid: the face's normal speed from the GCL (swept volume).
struct FaceFrame {
  Vec3 n;
  double area;
  double vn_grid;
};

// One side's physical flux per unit area (ALE) and its total enthalpy H, from the reciprocal
// 1/(gamma - 1) (loop-invariant: the Roe flux hoists it out of its face loop).
struct SideFlux {
  Conserved f;
  double h;
};
constexpr SideFlux side_flux(const Primitive& q, const Vec3& n, double vn_grid, double gamma, double inv_gm1) noexcept {
  const double kinetic = 0.5 * (q.u * q.u + q.v * q.v + q.w * q.w);
  const double p_gm1 = q.p * inv_gm1;  // p / (gamma - 1)
  const double un = q.u * n.x + q.v * n.y + q.w * n.z;
  const double ur = un - vn_grid;
  const double m = q.rho * ur;
  return {{m, m * q.u + q.p * n.x, m * q.v + q.p * n.y, m * q.w + q.p * n.z, (p_gm1 + q.rho * kinetic) * ur + q.p * un},
          gamma * p_gm1 / q.rho + kinetic};
}

// Per unit area.
constexpr Conserved euler_flux(const Primitive& q, const Vec3& n, double vn_grid, const GasParams& gas) noexcept {
  return side_flux(q, n, vn_grid, gas.gamma, 1.0 / (gas.gamma - 1.0)).f;
}

}  // namespace flightsim::solver
