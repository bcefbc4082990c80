// SPDX-License-Identifier: MIT
#pragma once
// Coarse levels for the inner iterations' multigrid (time/multigrid.hpp): cells agglomerated
// into groups of about eight, level by level (Mavriplis & Venkatakrishnan, Computers & Fluids
// 26, 1997: agglomeration multigrid on unstructured grids). A coarse cell's volume is its
// members' sum; a coarse interior face joins two neighbouring groups and its area vector is
// the sum of the finer faces between them (so a coarse cell stays closed and a uniform stream
// stays uniform); each finer boundary face stays a boundary face of its group (same kind, same
// geometry). Faces to another rank's cells and sliding-interface faces have no coarse
// counterpart: the coarse problems hold their fluxes at the finer level's (FAS forcing).
// Each rank agglomerates its own owned cells. No I/O, no MPI.
#include "assembly/gradient_limiter.hpp"
#include "mesh/mesh.hpp"
#include "motion/grid_geometry.hpp"

#include <cstdint>
#include <optional>
#include <vector>

namespace flightsim::solver {

struct CoarseLevel {
  Mesh mesh;         // cells (volume only), faces (owner, neighbour), patches (wall, farfield); all owned
  GridGeometry geo;  // nx ny nz area vn_grid per face, volume per cell
  std::optional<CellFaces> cell_faces;
  std::vector<CellIdx> parent;  // per owned cell of the finer level: its group here
  // Per coarse face: the finer faces it sums, each with the sign of its normal against the
  // coarse face's (CSR); boundary faces have one each, of sign +1.
  std::vector<std::uint32_t> finer_offset;
  std::vector<FaceIdx> finer_face;
  std::vector<signed char> finer_sign;
};

// Up to `max_levels` levels below `fine` (whose owned cells `fine_cf` lists), each about eight
// times coarser, stopping before a level would have fewer than `min_cells` cells. Built once;
// the geometry is filled by update_coarse_geometry.
[[nodiscard]] std::vector<CoarseLevel> build_coarse_levels(const Mesh& fine, const CellFaces& fine_cf, int max_levels,
                                                           CellIdx min_cells = 64);

// The level's face normals, areas and grid speeds from the finer level's (after every move of
// the grid: the fine faces' swept volumes give the coarse ones'). No allocation.
void update_coarse_geometry(const GridGeometry& finer, CoarseLevel& level);

}  // namespace flightsim::solver
