// SPDX-License-Identifier: MIT
#pragma once
// Volume sources of momentum and energy, integrated over a cell (solver units, inertial
// frame): what a rotor model puts into the air. The residual subtracts them (R = fluxes out).
#include "mesh/mesh.hpp"
#include "geometry/vec3.hpp"

namespace flightsim::solver {

struct CellSource {
  CellIdx cell = 0;
  Vec3 momentum;        // force on the air in the cell
  double energy = 0.0;  // its power, force . velocity
};

}  // namespace flightsim::solver
