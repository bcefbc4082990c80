// SPDX-License-Identifier: MIT
#pragma once
// Where a physical step's inner iterations start on turning zones (issue 4).
//
// The state is kept in inertial axes, so a cell of a spinning rotor zone sees its velocity turn
// by the zone's turn every step even where the flow is steady in the zone's frame (about the
// blades) or axisymmetric about the spin axis (the inflow and the wake in hover): at 6 degrees
// a step, 10 % of the in-plane velocity. The explicit pseudo-time iterations close only part of
// that each step (about two thirds in 4 iterations near the blades), and what they leave acts
// on the air as a force against the zone's motion: a spinning bladeless zone with an actuator
// disk in it gave 26 % less thrust than the same zone at rest (solver_ranks/README.md).
// Starting each step from q^n with each turning zone's disturbance of the free stream turned
// with the zone removes that lag where it is exact and leaves a uniform stream (any wind) as it
// is, bit for bit. The converged step does not depend on where it started.
#include "mesh/fields.hpp"
#include "mesh/mesh.hpp"
#include "motion/rigid_pose.hpp"
#include "numerics/eos.hpp"

#include <span>

namespace flightsim::solver {

// The turn of a zone over a step: R(after) R(before)^T (inertial axes); `turns` false when the
// attitude did not change at all, so that a zone at rest keeps its state bit for bit.
struct ZoneTurn {
  Rotation turn{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  bool turns = false;
};

inline ZoneTurn zone_turn(const Quaternion& before, const Quaternion& after) noexcept {
  if (before.w == after.w && before.x == after.x && before.y == after.y && before.z == after.z) return {};
  return {rotation_of(after * Quaternion{before.w, -before.x, -before.y, -before.z}), true};
}

// For each of the first n cells in a turning zone: momentum m = rho u_inf + R (m - rho u_inf),
// with the pressure kept (the energy takes the kinetic energy's change).
inline void turn_disturbances_with_zones(std::span<const ZoneIdx> cell_zone, CellIdx n,
                                         std::span<const ZoneTurn> turns, const Primitive& freestream, Field5& q) {
  const Vec3 u_inf{freestream.u, freestream.v, freestream.w};
  for (CellIdx i = 0; i < n; ++i) {
    const ZoneTurn& t = turns[cell_zone[i]];
    if (!t.turns) continue;
    const double rho = q.c[0][i];
    const Vec3 m{q.c[1][i], q.c[2][i], q.c[3][i]};
    const Vec3 m_inf = rho * u_inf;
    const Vec3 turned = m_inf + apply(t.turn, m - m_inf);
    q.c[1][i] = turned.x, q.c[2][i] = turned.y, q.c[3][i] = turned.z;
    q.c[4][i] += 0.5 * (dot(turned, turned) - dot(m, m)) / rho;
  }
}

}  // namespace flightsim::solver
