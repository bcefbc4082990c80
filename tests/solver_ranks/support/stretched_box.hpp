// SPDX-License-Identifier: MIT
#pragma once
// Hexahedra on a tensor-product grid with uniform spacing in a core box and geometric
// stretching outside it: rotor tests need fine cells at the disk and room for the wake
// without a million cells. All six sides in the physical group "farfield".
#include "mesh/raw_mesh.hpp"

#include <vector>

namespace flightsim::solver::testing {

// Coordinates from lo to hi: spacing h on [core_lo, core_hi] (both on the grid: core_lo =
// lo_core_node), growing by `ratio` per cell outside, the last cell ending exactly at lo / hi.
[[nodiscard]] std::vector<double> stretched_coordinates(double lo, double core_lo, double core_hi, double hi, double h,
                                                        double ratio);

[[nodiscard]] RawMesh hex_grid(const std::vector<double>& x, const std::vector<double>& y, const std::vector<double>& z);

}  // namespace flightsim::solver::testing
