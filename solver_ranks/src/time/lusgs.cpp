// SPDX-License-Identifier: MIT
#include "time/lusgs.hpp"

#include "numerics/euler_flux.hpp"

#include <cmath>

namespace flightsim::solver {

namespace {

// 1/2 (dF - omega rho S dQ) of cell j seen from cell i across face f; sign +1 when i owns f
// (n points from i to j), -1 otherwise (the ALE flux is odd in (n, vn_grid)).
Conserved off_diagonal(const GridGeometry& geo, FaceIdx f, double sign, const Primitive& qi, const Primitive& qj,
                       const Conserved& dqj, const LusgsParams& prm) {
  const Vec3 n{geo.nx[f], geo.ny[f], geo.nz[f]};
  const double vn = geo.vn_grid[f];
  const Primitive moved = to_primitive(to_conserved(qj, prm.gas) + dqj, prm.gas);
  const Conserved d_flux = euler_flux(moved, n, vn, prm.gas) - euler_flux(qj, n, vn, prm.gas);
  // Spectral radius at the arithmetic mean of the two cells.
  const double un = 0.5 * ((qi.u + qj.u) * n.x + (qi.v + qj.v) * n.y + (qi.w + qj.w) * n.z) - vn;
  const double c = std::sqrt(prm.gas.gamma * (qi.p + qj.p) / (qi.rho + qj.rho));
  const double rho_s = prm.omega * (std::abs(un) + c) * geo.area[f];
  const double half_s = 0.5 * geo.area[f];
  return (half_s * sign) * d_flux - (0.5 * rho_s) * dqj;
}

}  // namespace

void lusgs_update(const Mesh& mesh, const GridGeometry& geo, const CellFaces& cf, const PrimitiveField& prim,
                  const std::vector<double>& spectral, const Field5& res, const LusgsParams& prm, Field5& dq) {
  const CellIdx n = mesh.n_owned;
  const double diag_share = 1.0 / prm.cfl + 0.5 * prm.omega;
  auto diagonal = [&](CellIdx i) { return diag_share * spectral[i] + prm.a0_over_dt * geo.volume[i]; };
  // Lower sweep: neighbours before i hold dQ*, those after it are not yet touched (zero).
  for (CellIdx i = 0; i < n; ++i) {
    Conserved rhs{-res.c[0][i], -res.c[1][i], -res.c[2][i], -res.c[3][i], -res.c[4][i]};
    const Primitive qi = prim.q[i];
    for (std::uint32_t k = cf.offset[i]; k < cf.offset[i + 1]; ++k) {
      const CellIdx j = cf.across[k];
      if (j >= i) continue;  // later cells, the boundary marker and (on a partition) halo cells
      rhs = rhs - off_diagonal(geo, cf.faces[k], cf.is_owner[k] ? 1.0 : -1.0, qi, prim.q[j], gather_conserved(dq, j), prm);
    }
    scatter(dq, i, (1.0 / diagonal(i)) * rhs);
  }
  // Upper sweep: neighbours after i hold their final dQ.
  for (CellIdx i = n; i-- > 0;) {
    Conserved sum{};
    const Primitive qi = prim.q[i];
    for (std::uint32_t k = cf.offset[i]; k < cf.offset[i + 1]; ++k) {
      const CellIdx j = cf.across[k];
      if (j <= i || j >= n) continue;  // earlier cells, the boundary marker, halo cells
      sum = sum + off_diagonal(geo, cf.faces[k], cf.is_owner[k] ? 1.0 : -1.0, qi, prim.q[j], gather_conserved(dq, j), prm);
    }
    scatter(dq, i, gather_conserved(dq, i) - (1.0 / diagonal(i)) * sum);
  }
}

}  // namespace flightsim::solver
