// SPDX-License-Identifier: MIT
#pragma once
// Driver of the Barth-Jespersen-type limiter (numerics/limiters.hpp): per owned cell, the
// bounds over its face neighbours (and boundary ghosts), the factor phi_i for each primitive
// from every face of the cell, and the scaling grad_i *= phi_i. Cell by cell through a
// cell-to-face list, so bounds and factors stay in registers (a face loop scattering them to
// per-cell arrays took half of a limited second-order residual). The least-squares sums stay a
// face loop: summed cell by cell (each face's difference twice, its weights gathered) they cost
// more than the scatter they save (measured: 10 % slower on the sphere mesh).
#include "assembly/boundary_conditions.hpp"
#include "assembly/residual.hpp"
#include "mesh/fields.hpp"
#include "assembly/least_squares.hpp"
#include "motion/grid_geometry.hpp"

namespace flightsim::solver {

// Faces of each owned cell (CSR), in increasing face order, with the cell across each and the
// MUSCL offset from the cell to each face (read in order, instead of by face index: gathering
// the offsets by face was the limiter's most expensive load, 16 % of it on the sphere mesh).
struct CellFaces {
  static constexpr CellIdx boundary = ~CellIdx{0};
  std::vector<std::uint32_t> offset;   // n_owned + 1
  std::vector<FaceIdx> faces;
  std::vector<CellIdx> across;         // per entry: the other cell of the face, or `boundary`
  std::vector<std::uint8_t> is_owner;  // per entry: 1 if the cell is the face's owner
  std::vector<BoundaryKind> kind;      // per boundary face (index f - n_interior)
  std::vector<Vec3> offset_to_face;    // per entry: face centroid minus cell centre (update_offsets)
  CellFaces(const Mesh& mesh, const GridGeometry& geo);
  // Copies the geometry's MUSCL offsets in entry order; after every move of the grid. No allocation.
  void update_offsets(const GridGeometry& geo);
};

// `solve_first`: grad holds least-squares right-hand sides, solved cell by cell here (one pass
// over the gradients instead of two).
void limit_gradients(const Mesh& mesh, const GridGeometry& geo, const PrimitiveField& prim, const BoundaryData& bc,
                     const GasParams& gas, const CellFaces& cf, const LimiterParams& limiter, GradientField& grad,
                     const LsqMatrices* solve_first = nullptr);
// The same for the owned `cells` only (bit for bit each cell's result of the whole pass).
void limit_gradients_of_cells(const Mesh& mesh, const GridGeometry& geo, const PrimitiveField& prim,
                              const BoundaryData& bc, const GasParams& gas, const CellFaces& cf,
                              const LimiterParams& limiter, std::span<const CellIdx> cells, GradientField& grad,
                              const LsqMatrices* solve_first = nullptr);

}  // namespace flightsim::solver
