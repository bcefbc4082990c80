// SPDX-License-Identifier: MIT
#pragma once
// Matrix-free LU-SGS for the dual-time inner iterations (Yoon & Jameson, AIAA J. 26, 1988; in
// the unstructured, flux-difference form of Luo, Baum & Loehner, J. Comput. Phys. 146, 1998, and
// Sharov & Nakahashi, AIAA J. 36, 1998). One implicit pseudo-time step of
//   (V/dtau + a0 V/dt) dQ_i + sum_f [A+_f dQ_i + A-_f dQ_j] S_f = -R*_i,
// with the split Jacobians A+- = (A +- omega rho_f I) / 2, rho_f = |u.n - vn_grid| + c the
// face's spectral radius, and A dQ taken as the flux change:
//   D_i = V/dtau + a0 V/dt + omega/2 sum_f rho_f S_f,
//   lower sweep (i ascending):  dQ*_i = [-R*_i - 1/2 sum_{j<i} (dF_j - omega rho S dQ*_j)] / D_i,
//   upper sweep (i descending): dQ_i  = dQ*_i - 1/2 sum_{j>i} (dF_j - omega rho S dQ_j) / D_i,
//   dF_j = [F(Q_j + dQ_j) - F(Q_j)] . n_(i->j) S  (ALE flux, so grid motion needs nothing else).
// The cell order is the mesh's (reverse Cuthill-McKee). Boundary, sliding-interface and halo
// faces enter the diagonal only: on a partition each rank sweeps its own cells (block Jacobi
// across ranks), so results depend on the rank count to within the inner convergence.
#include "assembly/gradient_limiter.hpp"
#include "mesh/fields.hpp"
#include "motion/grid_geometry.hpp"

#include <vector>

namespace flightsim::solver {

struct LusgsParams {
  double cfl;        // pseudo-time CFL: V/dtau = sum_f rho_f S_f / cfl
  double a0_over_dt; // physical-time term a0 / dt (0 for a steady solve)
  double omega;      // spectral radius factor, >= 1 for a diagonally dominant D
  GasParams gas;
};

// dq = the LU-SGS update for the residual res (R*, owned cells) at the state prim, with
// spectral[i] = sum_f rho_f S_f over all faces of cell i (from the residual assembly).
// No allocation; dq must have the mesh's size.
void lusgs_update(const Mesh& mesh, const GridGeometry& geo, const CellFaces& cf, const PrimitiveField& prim,
                  const std::vector<double>& spectral, const Field5& res, const LusgsParams& prm, Field5& dq);

}  // namespace flightsim::solver
