// SPDX-License-Identifier: MIT
#include "assembly/gradient_limiter.hpp"

#include "numerics/limiters.hpp"

#include <algorithm>
#include <numeric>

namespace flightsim::solver {

LimiterWork::LimiterWork(const Mesh& mesh) : offset(mesh.n_owned + 1, 0) {
  const FaceSoA& F = mesh.faces;
  auto owned = [&](CellIdx c) { return c < mesh.n_owned; };
  for (FaceIdx f = 0; f < mesh.n_faces(); ++f) {
    if (owned(F.owner[f])) ++offset[F.owner[f] + 1];
    if (f < F.n_interior && owned(F.neighbour[f])) ++offset[F.neighbour[f] + 1];
  }
  std::partial_sum(offset.begin(), offset.end(), offset.begin());
  faces.resize(offset.back());
  across.resize(offset.back());
  std::vector<std::uint32_t> fill(offset.begin(), offset.end() - 1);
  for (FaceIdx f = 0; f < mesh.n_faces(); ++f) {
    const bool interior = f < F.n_interior;
    if (owned(F.owner[f])) {
      across[fill[F.owner[f]]] = interior ? F.neighbour[f] : boundary;
      faces[fill[F.owner[f]]++] = f;
    }
    if (interior && owned(F.neighbour[f])) {
      across[fill[F.neighbour[f]]] = F.owner[f];
      faces[fill[F.neighbour[f]]++] = f;
    }
  }
  kind.resize(mesh.n_faces() - F.n_interior);
  for (const Patch& p : mesh.patches)
    for (FaceIdx f = p.begin; f < p.end; ++f) kind[f - F.n_interior] = p.kind;
}

void limit_gradients(const Mesh& mesh, const GridGeometry& geo, const PrimitiveField& prim, const BoundaryData& bc,
                     const GasParams& gas, const LimiterWork& work, GradientField& grad, const LsqMatrices* solve_first) {
  const FaceSoA& F = mesh.faces;
  for (CellIdx i = 0; i < mesh.n_owned; ++i) {
    const Primitive qi = prim.q[i];
    Primitive lo = qi, hi = qi;
    const std::uint32_t b = work.offset[i], e = work.offset[i + 1];
    for (std::uint32_t k = b; k < e; ++k) {  // bounds: face neighbours and boundary ghosts
      const CellIdx j = work.across[k];
      Primitive qj;
      if (j != LimiterWork::boundary) {
        qj = prim.q[j];
      } else {
        const FaceIdx f = work.faces[k];
        const FaceFrame fr{{geo.nx[f], geo.ny[f], geo.nz[f]}, geo.area[f], geo.vn_grid[f]};
        qj = ghost_state(work.kind[f - F.n_interior], f, qi, fr, bc, gas);
      }
      for_each_primitive(lo, qj, [](double& a, double v) { a = std::min(a, v); });
      for_each_primitive(hi, qj, [](double& a, double v) { a = std::max(a, v); });
    }
    PrimitiveGradient& g = grad.g[i];
    if (solve_first != nullptr) lsq_solve_cell(*solve_first, i, g);
    Primitive d_pos{}, d_neg{};  // extreme increments to the face centroids (cell_limiter)
    const Vec3 xi{geo.cx[i], geo.cy[i], geo.cz[i]};
    for (std::uint32_t k = b; k < e; ++k) {
      const FaceIdx f = work.faces[k];
      const Vec3 dx = Vec3{geo.fx[f], geo.fy[f], geo.fz[f]} - xi;
      const Primitive d{dot(g.rho, dx), dot(g.u, dx), dot(g.v, dx), dot(g.w, dx), dot(g.p, dx)};
      for_each_primitive(d_pos, d, [](double& a, double v) { a = std::max(a, v); });
      for_each_primitive(d_neg, d, [](double& a, double v) { a = std::min(a, v); });
    }
    const Primitive phi{cell_limiter(d_pos.rho, d_neg.rho, hi.rho - qi.rho, lo.rho - qi.rho),
                        cell_limiter(d_pos.u, d_neg.u, hi.u - qi.u, lo.u - qi.u),
                        cell_limiter(d_pos.v, d_neg.v, hi.v - qi.v, lo.v - qi.v),
                        cell_limiter(d_pos.w, d_neg.w, hi.w - qi.w, lo.w - qi.w),
                        cell_limiter(d_pos.p, d_neg.p, hi.p - qi.p, lo.p - qi.p)};
    g.rho = phi.rho * g.rho, g.u = phi.u * g.u, g.v = phi.v * g.v, g.w = phi.w * g.w, g.p = phi.p * g.p;
  }
}

}  // namespace flightsim::solver
