// SPDX-License-Identifier: MIT
#include "assembly/gradient_limiter.hpp"

#include "numerics/limiters.hpp"

#include <algorithm>
#include <numeric>

namespace flightsim::solver {

CellFaces::CellFaces(const Mesh& mesh, const GridGeometry& geo) : offset(mesh.n_owned + 1, 0) {
  const FaceSoA& F = mesh.faces;
  auto owned = [&](CellIdx c) { return c < mesh.n_owned; };
  for (FaceIdx f = 0; f < mesh.n_faces(); ++f) {
    if (owned(F.owner[f])) ++offset[F.owner[f] + 1];
    if (f < F.n_interior && owned(F.neighbour[f])) ++offset[F.neighbour[f] + 1];
  }
  std::partial_sum(offset.begin(), offset.end(), offset.begin());
  faces.resize(offset.back());
  across.resize(offset.back());
  is_owner.resize(offset.back());
  offset_to_face.resize(offset.back());
  std::vector<std::uint32_t> fill(offset.begin(), offset.end() - 1);
  for (FaceIdx f = 0; f < mesh.n_faces(); ++f) {
    const bool interior = f < F.n_interior;
    if (owned(F.owner[f])) {
      const std::uint32_t k = fill[F.owner[f]]++;
      across[k] = interior ? F.neighbour[f] : boundary;
      faces[k] = f;
      is_owner[k] = 1;
    }
    if (interior && owned(F.neighbour[f])) {
      const std::uint32_t k = fill[F.neighbour[f]]++;
      across[k] = F.owner[f];
      faces[k] = f;
      is_owner[k] = 0;
    }
  }
  kind.resize(mesh.n_faces() - F.n_interior);
  for (const Patch& p : mesh.patches)
    for (FaceIdx f = p.begin; f < p.end; ++f) kind[f - F.n_interior] = p.kind;
  update_offsets(geo);
}

void CellFaces::update_offsets(const GridGeometry& geo) {
  for (std::size_t k = 0; k < faces.size(); ++k)
    offset_to_face[k] = is_owner[k] ? geo.owner_offset[faces[k]] : geo.neighbour_offset[faces[k]];
}

namespace {

void widen_bounds(Primitive& lo, Primitive& hi, const Primitive& qj) {
  for_each_primitive(lo, qj, [](double& a, double v) { a = std::min(a, v); });
  for_each_primitive(hi, qj, [](double& a, double v) { a = std::max(a, v); });
}

// grad_i *= phi_i from the extreme increments to the cell's face centroids (cell_limiter).
void limit_cell(const CellFaces& cf, std::uint32_t b, std::uint32_t e, const Primitive& qi,
                const Primitive& lo, const Primitive& hi, PrimitiveGradient& g) {
  Primitive d_pos{}, d_neg{};
  for (std::uint32_t k = b; k < e; ++k) {
    const Vec3& dx = cf.offset_to_face[k];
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

// grad_i *= phi_i = min_f venkatakrishnan_psi over the cell's faces.
void limit_cell_venkatakrishnan(const CellFaces& cf, std::uint32_t b, std::uint32_t e,
                                const Primitive& qi, const Primitive& lo, const Primitive& hi, double eps2,
                                PrimitiveGradient& g) {
  Primitive phi{1.0, 1.0, 1.0, 1.0, 1.0};
  auto limit = [&](double& ph, const Vec3& gk, const Vec3& dx, double q, double l, double h) {
    ph = std::min(ph, venkatakrishnan_psi(dot(gk, dx), h - q, l - q, eps2));
  };
  for (std::uint32_t k = b; k < e; ++k) {
    const Vec3& dx = cf.offset_to_face[k];
    limit(phi.rho, g.rho, dx, qi.rho, lo.rho, hi.rho);
    limit(phi.u, g.u, dx, qi.u, lo.u, hi.u);
    limit(phi.v, g.v, dx, qi.v, lo.v, hi.v);
    limit(phi.w, g.w, dx, qi.w, lo.w, hi.w);
    limit(phi.p, g.p, dx, qi.p, lo.p, hi.p);
  }
  g.rho = phi.rho * g.rho, g.u = phi.u * g.u, g.v = phi.v * g.v, g.w = phi.w * g.w, g.p = phi.p * g.p;
}

// Cell i's bounds, the solve if asked, and its limiting.
inline void limit_cell_gradient(const GridGeometry& geo, const PrimitiveField& prim, const BoundaryData& bc,
                                const GasParams& gas, const CellFaces& cf, bool venkat, double k3, FaceIdx n_interior,
                                CellIdx i, GradientField& grad, const LsqMatrices* solve_first) {
  const Primitive qi = prim.q[i];
  Primitive lo = qi, hi = qi;
  const std::uint32_t b = cf.offset[i], e = cf.offset[i + 1];
  for (std::uint32_t k = b; k < e; ++k) {  // bounds: face neighbours and boundary ghosts
    const CellIdx j = cf.across[k];
    const FaceIdx f = cf.faces[k];
    widen_bounds(lo, hi, j != CellFaces::boundary ? prim.q[j]
                                                  : ghost_state(cf.kind[f - n_interior], f, qi, face_frame(geo, f), bc, gas));
  }
  if (solve_first != nullptr) lsq_solve_cell(*solve_first, i, grad.g[i]);
  if (venkat)
    limit_cell_venkatakrishnan(cf, b, e, qi, lo, hi, k3 * geo.volume[i], grad.g[i]);  // (K h)^3, h^3 = V
  else
    limit_cell(cf, b, e, qi, lo, hi, grad.g[i]);
}

}  // namespace

void limit_gradients(const Mesh& mesh, const GridGeometry& geo, const PrimitiveField& prim, const BoundaryData& bc,
                     const GasParams& gas, const CellFaces& cf, const LimiterParams& limiter, GradientField& grad,
                     const LsqMatrices* solve_first) {
  const bool venkat = limiter.kind == LimiterKind::venkatakrishnan;
  const double k3 = limiter.k * limiter.k * limiter.k;
  for (CellIdx i = 0; i < mesh.n_owned; ++i)
    limit_cell_gradient(geo, prim, bc, gas, cf, venkat, k3, mesh.faces.n_interior, i, grad, solve_first);
}

void limit_gradients_of_cells(const Mesh& mesh, const GridGeometry& geo, const PrimitiveField& prim,
                              const BoundaryData& bc, const GasParams& gas, const CellFaces& cf,
                              const LimiterParams& limiter, std::span<const CellIdx> cells, GradientField& grad,
                              const LsqMatrices* solve_first) {
  const bool venkat = limiter.kind == LimiterKind::venkatakrishnan;
  const double k3 = limiter.k * limiter.k * limiter.k;
  for (const CellIdx i : cells)
    limit_cell_gradient(geo, prim, bc, gas, cf, venkat, k3, mesh.faces.n_interior, i, grad, solve_first);
}

}  // namespace flightsim::solver
