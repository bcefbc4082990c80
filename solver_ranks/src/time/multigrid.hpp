// SPDX-License-Identifier: MIT
#pragma once
// Agglomeration multigrid for the dual-time inner iterations (full approximation storage,
// Brandt 1977; on agglomerated unstructured grids, Mavriplis & Venkatakrishnan 1997). The
// flights' inner problem is stiff: c dt / h is 100-150, so a step is nearly a steady problem,
// and the LU-SGS sweeps damp its long waves by little an iteration (solver_ranks/README.md,
// "Inner solvers"). A coarse-grid correction takes the fine residual down the levels, where
// each long wave is a short one:
//   on level l the state q_l^0 is the volume mean of the finer one, and the problem
//     R*_l(q_l) + P_l = 0,   P_l = sum_{finer} R* - R*_l(q_l^0),
//   with R*_l the first-order Roe residual over the coarse faces plus V a0 q / dt (the time
//   term's history is constant, so in P); one LU-SGS sweep pair (time/lusgs.hpp) per level on
//   the way down, then the level below corrects it; the correction q_l - q_l^0 is injected
//   into the finer cells after one smoothing pass (each finer cell takes the volume mean over
//   itself and its face neighbours: a group's edge is then no jump); a cell whose state would
//   lose positivity keeps its own.
// On a partition each rank's levels hold only its own cells (no communication: the faces to
// other ranks' cells keep their fine fluxes through P), as the LU-SGS sweeps do.
#include "assembly/boundary_conditions.hpp"
#include "mesh/fields.hpp"
#include "numerics/roe_flux.hpp"
#include "time/agglomeration.hpp"
#include "time/lusgs.hpp"

#include <vector>

namespace flightsim::solver {

class MultigridCorrection {
 public:
  // Levels below `fine` (its owned cells in `fine_cf`), at most `levels`. Keeps a reference to
  // `fine` (its faces smooth the injected correction), which must outlive it, as FlowSolver's.
  MultigridCorrection(const Mesh& fine, const CellFaces& fine_cf, int levels);

  [[nodiscard]] int levels() const noexcept { return static_cast<int>(levels_.size()); }
  [[nodiscard]] CellIdx cells(int level) const { return levels_.at(level).mesh.n_owned; }

  // After every move of the fine grid.
  void update_geometry(const GridGeometry& fine_geo);

  // q (owned fine cells) += the coarse-grid correction for the unsteady residual `fine_res`
  // (R* of q, owned cells); prm carries the physical-time term's a0 / dt. No allocation.
  void correct(const Field5& fine_res, const BoundaryData& bc, const RoeParams& roe, const LusgsParams& prm,
               Field5& q);

 private:
  struct Work {
    Field5 q0, q, res, forcing, dq;
    PrimitiveField prim;
    std::vector<double> spectral;
  };
  // res = R*_l(q) + forcing (or without it when `with_forcing` is false); fills prim and spectral.
  void residual(int l, const Field5& q, bool with_forcing, const BoundaryData& bc, const RoeParams& roe,
                const LusgsParams& prm);
  void cycle(int l, const BoundaryData& bc, const RoeParams& roe, const LusgsParams& prm);

  std::vector<CoarseLevel> levels_;
  std::vector<Work> work_;
  std::vector<double> fine_volume_;
  CellIdx n_fine_ = 0;
  const Mesh* fine_ = nullptr;
  // Per injection target (the fine level, then levels 0 .. L-2): the smoothed correction's
  // sums, and each cell's volume plus its neighbours' (constant under rigid motion).
  std::vector<Field5> delta_;
  std::vector<std::vector<double>> weight_;
};

}  // namespace flightsim::solver
