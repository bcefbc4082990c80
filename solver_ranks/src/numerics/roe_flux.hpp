// SPDX-License-Identifier: MIT
#pragma once
// Roe (1981) flux-difference splitting in ALE form,
//   F = A/2 [F(qL)·n + F(qR)·n - vn_grid (qL + qR) - sum_k |lambda_k - vn_grid| alpha_k r_k],
// with Harten's (1983) entropy fix on the acoustic waves. Grid motion shifts the eigenvalues
// only; the eigenvectors are those of the fixed-face Roe matrix (e.g. Blazek, Computational Fluid
// Dynamics, 2nd ed., eqs. 4.89-4.91).
#include "numerics/euler_flux.hpp"

#include <cmath>

namespace flightsim::solver {

struct RoeParams {
  double gamma = 1.4;
  double entropy_fix = 0.1;  // Harten's delta as a fraction of the Roe-averaged sound speed
};

struct FaceFlux {
  Conserved f;            // already multiplied by the face area; leaves the owner through n
  double max_wave_speed;  // |un - vn_grid| + c at the Roe state (for local pseudo-time steps)
};

// Harten: |lambda| smoothed to (lambda^2 + delta^2) / (2 delta) for |lambda| < delta.
constexpr double harten_abs(double lambda, double delta) noexcept {
  const double a = lambda < 0.0 ? -lambda : lambda;
  return a >= delta ? a : 0.5 * (lambda * lambda + delta * delta) / delta;
}

[[nodiscard]] inline FaceFlux roe_flux(const Primitive& left, const Primitive& right, const FaceFrame& face,
                                       const RoeParams& prm) noexcept {
  const Vec3& n = face.n;
  const double inv_gm1 = 1.0 / (prm.gamma - 1.0);  // loop-invariant in a face loop: hoisted
  const SideFlux fl = side_flux(left, n, face.vn_grid, prm.gamma, inv_gm1);
  const SideFlux fr = side_flux(right, n, face.vn_grid, prm.gamma, inv_gm1);

  // Roe averages.
  const double sl = std::sqrt(left.rho), sr = std::sqrt(right.rho);
  const double wl = sl / (sl + sr), wr = 1.0 - wl;
  const double rho = sl * sr;
  const Vec3 u{wl * left.u + wr * right.u, wl * left.v + wr * right.v, wl * left.w + wr * right.w};
  const double h = wl * fl.h + wr * fr.h;
  const double q2 = dot(u, u);
  const double c2 = (prm.gamma - 1.0) * (h - 0.5 * q2);
  const double c = std::sqrt(c2);
  const double inv_c2 = 1.0 / c2;
  const double un = dot(u, n);
  const double ur = un - face.vn_grid;

  const double delta = prm.entropy_fix * c;
  const double l1 = harten_abs(ur - c, delta);
  const double l2 = ur < 0.0 ? -ur : ur;  // contact/shear: no fix, so stationary contacts stay exact
  const double l3 = harten_abs(ur + c, delta);

  const double d_rho = right.rho - left.rho;
  const double d_p = right.p - left.p;
  const Vec3 d_u{right.u - left.u, right.v - left.v, right.w - left.w};
  const double d_un = dot(d_u, n);

  const double a1 = l1 * (d_p - rho * c * d_un) * (0.5 * inv_c2);
  const double a3 = l3 * (d_p + rho * c * d_un) * (0.5 * inv_c2);
  const double a2 = l2 * (d_rho - d_p * inv_c2);
  const Vec3 d_ut = d_u - d_un * n;  // shear part of the velocity jump
  const double l2_rho = l2 * rho;

  Conserved diss{};
  diss.rho = a1 + a2 + a3;
  diss.rho_u = a1 * (u.x - c * n.x) + a2 * u.x + l2_rho * d_ut.x + a3 * (u.x + c * n.x);
  diss.rho_v = a1 * (u.y - c * n.y) + a2 * u.y + l2_rho * d_ut.y + a3 * (u.y + c * n.y);
  diss.rho_w = a1 * (u.z - c * n.z) + a2 * u.z + l2_rho * d_ut.z + a3 * (u.z + c * n.z);
  diss.rho_E = a1 * (h - c * un) + a2 * 0.5 * q2 + l2_rho * dot(u, d_ut) + a3 * (h + c * un);

  const double half_area = 0.5 * face.area;
  return {half_area * (fl.f + fr.f - diss), l2 + c};
}

}  // namespace flightsim::solver
