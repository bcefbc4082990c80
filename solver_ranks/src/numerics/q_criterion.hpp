// SPDX-License-Identifier: MIT
#pragma once
// Q-criterion (Hunt, Wray & Moin 1988): Q = (|W|^2 - |S|^2) / 2 with S, W the symmetric and
// antisymmetric parts of the velocity gradient G_ij = du_i/dx_j; equivalently Q = -G_ij G_ji / 2.
#include "geometry/vec3.hpp"

namespace flightsim::solver {

// Rows of G: grad u, grad v, grad w.
constexpr double q_criterion(const Vec3& gu, const Vec3& gv, const Vec3& gw) noexcept {
  return -0.5 * (gu.x * gu.x + gv.y * gv.y + gw.z * gw.z + 2.0 * (gu.y * gv.x + gu.z * gw.x + gv.z * gw.y));
}

}  // namespace flightsim::solver
