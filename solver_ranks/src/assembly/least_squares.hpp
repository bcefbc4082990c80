// SPDX-License-Identifier: MIT
#pragma once
// Weighted least-squares cell gradients (e.g. Blazek, 2nd ed., §5.3.3), inverse-distance-squared
// weights over the face neighbours, boundary faces through their ghost at the mirrored centre:
//   grad_i = M_i^{-1} sum_j w_ij (phi_j - phi_i) d_ij,  M_i = sum_j w_ij d_ij d_ij^T,  w = 1/|d|^2.
// Exact for linear fields on any mesh, which Green-Gauss with averaged face values is not.
#include "assembly/boundary_conditions.hpp"
#include "assembly/node_stencil.hpp"
#include "mesh/fields.hpp"
#include "motion/grid_geometry.hpp"

#include <array>
#include <span>
#include <vector>

namespace flightsim::solver {

// Per cell, the symmetric inverse of M: xx, xy, xz, yy, yz, zz (blocked per cell).
struct LsqMatrices {
  std::vector<std::array<double, 6>> inv;  // per cell
  std::vector<Vec3> weighted_d;            // per interior face: d / |d|^2, d = x_neighbour - x_owner
  explicit LsqMatrices(std::size_t cells = 0, std::size_t interior_faces = 0) : inv(cells), weighted_d(interior_faces) {}
};

// Depends on the geometry only: call again after the grid moves. No allocation.
void update_lsq_matrices(const Mesh& mesh, const GridGeometry& geo, LsqMatrices& lsq);

// The same over each owned cell's node neighbours instead of its face neighbours (boundary
// faces as above); then lsq_add_stencil (which sets the sums, no fill_zero needed),
// lsq_add_boundary and the solve.
void update_lsq_matrices(const Mesh& mesh, const GridGeometry& geo, const NodeStencil& stencil, LsqMatrices& lsq);
void lsq_add_stencil(const Mesh& mesh, const GridGeometry& geo, const NodeStencil& stencil, const PrimitiveField& prim,
                     GradientField& grad);

// In pieces for the partitioned driver (after grad.fill_zero()): interior faces [begin, end),
// then boundary faces and the solve, for owned cells only (halo rows come from the exchange).
void lsq_add_interior(const Mesh& mesh, const LsqMatrices& lsq, const PrimitiveField& prim, FaceIdx begin, FaceIdx end,
                      GradientField& grad);
void lsq_add_boundary(const Mesh& mesh, const GridGeometry& geo, const PrimitiveField& prim, const BoundaryData& bc,
                      const GasParams& gas, GradientField& grad);
// The sums of lsq_add_interior (or, given `stencil`, of lsq_add_stencil) and lsq_add_boundary
// for the owned `cells` only, each cell's added in the whole-mesh passes' order (its faces by
// index), so bit for bit theirs; other cells are left as they are. For loads that read a few
// cells' gradients (the walls'). The halo primitives must be in place.
struct CellFaces;  // assembly/gradient_limiter.hpp
void lsq_sums_of_cells(const Mesh& mesh, const GridGeometry& geo, const LsqMatrices& lsq, const CellFaces& cf,
                       const NodeStencil* stencil, const PrimitiveField& prim, const BoundaryData& bc,
                       const GasParams& gas, std::span<const CellIdx> cells, GradientField& grad);
// grad_i = M_i^{-1} (sum of the weighted differences), for owned cells; one cell at a time for
// a caller that visits the cells anyway (the limiter).
inline void lsq_solve_cell(const LsqMatrices& lsq, CellIdx i, PrimitiveGradient& g) {
  const auto& m = lsq.inv[i];
  auto solve = [&](Vec3& b) {
    b = {m[0] * b.x + m[1] * b.y + m[2] * b.z, m[1] * b.x + m[3] * b.y + m[4] * b.z, m[2] * b.x + m[4] * b.y + m[5] * b.z};
  };
  solve(g.rho), solve(g.u), solve(g.v), solve(g.w), solve(g.p);
}
void lsq_solve(const Mesh& mesh, const LsqMatrices& lsq, GradientField& grad);
void lsq_solve_cells(const LsqMatrices& lsq, std::span<const CellIdx> cells, GradientField& grad);
void lsq_add_boundary_and_solve(const Mesh& mesh, const GridGeometry& geo, const LsqMatrices& lsq,
                                const PrimitiveField& prim, const BoundaryData& bc, const GasParams& gas,
                                GradientField& grad);

void least_squares_gradients(const Mesh& mesh, const GridGeometry& geo, const LsqMatrices& lsq, const PrimitiveField& prim,
                             const BoundaryData& bc, const GasParams& gas, GradientField& grad);

}  // namespace flightsim::solver
