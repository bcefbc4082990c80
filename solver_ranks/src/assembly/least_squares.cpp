// SPDX-License-Identifier: MIT
#include "assembly/least_squares.hpp"

#include "assembly/gradient_limiter.hpp"

namespace flightsim::solver {

namespace {

Vec3 cell_centre(const GridGeometry& g, CellIdx i) { return {g.cx[i], g.cy[i], g.cz[i]}; }

// The ghost centre mirrors the cell centre across the face plane.
Vec3 ghost_offset(const GridGeometry& g, FaceIdx f, CellIdx i) {
  const Vec3 n{g.nx[f], g.ny[f], g.nz[f]};
  return (2.0 * dot(Vec3{g.fx[f], g.fy[f], g.fz[f]} - cell_centre(g, i), n)) * n;
}

void add_moment(std::array<double, 6>& m, const Vec3& d) {
  const double w = 1.0 / dot(d, d);
  m[0] += w * d.x * d.x, m[1] += w * d.x * d.y, m[2] += w * d.x * d.z;
  m[3] += w * d.y * d.y, m[4] += w * d.y * d.z, m[5] += w * d.z * d.z;
}

void add_rhs(GradientField& g, CellIdx i, const Vec3& wd, const Primitive& dq) {
  for_each_primitive(g.g[i], dq, [&](Vec3& gk, double v) { gk += v * wd; });
}

Primitive difference(const Primitive& a, const Primitive& b) {
  return {a.rho - b.rho, a.u - b.u, a.v - b.v, a.w - b.w, a.p - b.p};
}

FaceFrame frame(const GridGeometry& g, FaceIdx f) { return {{g.nx[f], g.ny[f], g.nz[f]}, g.area[f], g.vn_grid[f]}; }

// Boundary face f's ghost term of its owner i's sums.
void add_ghost_sum(const GridGeometry& geo, FaceIdx f, BoundaryKind kind, CellIdx i, const Primitive& qi,
                   const BoundaryData& bc, const GasParams& gas, GradientField& grad) {
  const Vec3 d = ghost_offset(geo, f, i);
  add_rhs(grad, i, (1.0 / dot(d, d)) * d, difference(ghost_state(kind, f, qi, frame(geo, f), bc, gas), qi));
}

// Cell i's sums over its node neighbours.
PrimitiveGradient stencil_sums(const GridGeometry& geo, const NodeStencil& stencil, const PrimitiveField& prim,
                               CellIdx i) {
  const Vec3 xi = cell_centre(geo, i);
  const Primitive qi = gather_primitive(prim, i);
  PrimitiveGradient g{};
  for (std::uint32_t k = stencil.offset[i]; k < stencil.offset[i + 1]; ++k) {
    const CellIdx j = stencil.cells[k];
    const Vec3 d = cell_centre(geo, j) - xi;
    const Vec3 wd = (1.0 / dot(d, d)) * d;
    const Primitive dq = difference(gather_primitive(prim, j), qi);
    for_each_primitive(g, dq, [&](Vec3& gk, double v) { gk += v * wd; });
  }
  return g;
}

// The symmetric 3x3 moments of owned cells inverted in place by cofactors (halo rows are partial).
void invert_moments(CellIdx n_owned, LsqMatrices& lsq) {
  for (CellIdx i = 0; i < n_owned; ++i) {
    auto& m = lsq.inv[i];
    const double a = m[0], b = m[1], c = m[2], d = m[3], e = m[4], f = m[5];
    const double c00 = d * f - e * e, c01 = c * e - b * f, c02 = b * e - c * d;
    const double det = a * c00 + b * c01 + c * c02;
    const double s = 1.0 / det;
    m = {s * c00, s * c01, s * c02, s * (a * f - c * c), s * (b * c - a * e), s * (a * d - b * b)};
  }
}

void add_ghost_moments(const Mesh& mesh, const GridGeometry& geo, LsqMatrices& lsq) {
  const FaceSoA& F = mesh.faces;
  for (FaceIdx f = F.n_interior; f < mesh.n_faces(); ++f) add_moment(lsq.inv[F.owner[f]], ghost_offset(geo, f, F.owner[f]));
}

}  // namespace

void update_lsq_matrices(const Mesh& mesh, const GridGeometry& geo, LsqMatrices& lsq) {
  lsq.inv.resize(mesh.n_cells());  // no-ops once sized (the solver sizes them up front)
  lsq.weighted_d.resize(mesh.faces.n_interior);
  for (auto& m : lsq.inv) m = {};
  auto accumulate = [&](CellIdx i, const Vec3& d) { add_moment(lsq.inv[i], d); };
  const FaceSoA& F = mesh.faces;
  for (FaceIdx f = 0; f < F.n_interior; ++f) {
    const Vec3 d = cell_centre(geo, F.neighbour[f]) - cell_centre(geo, F.owner[f]);
    accumulate(F.owner[f], d);
    accumulate(F.neighbour[f], -d);
    lsq.weighted_d[f] = (1.0 / dot(d, d)) * d;
  }
  add_ghost_moments(mesh, geo, lsq);
  invert_moments(mesh.n_owned, lsq);
}

void update_lsq_matrices(const Mesh& mesh, const GridGeometry& geo, const NodeStencil& stencil, LsqMatrices& lsq) {
  lsq.inv.resize(mesh.n_cells());
  for (auto& m : lsq.inv) m = {};
  for (CellIdx i = 0; i < mesh.n_owned; ++i) {
    const Vec3 xi = cell_centre(geo, i);
    for (std::uint32_t k = stencil.offset[i]; k < stencil.offset[i + 1]; ++k)
      add_moment(lsq.inv[i], cell_centre(geo, stencil.cells[k]) - xi);
  }
  add_ghost_moments(mesh, geo, lsq);
  invert_moments(mesh.n_owned, lsq);
}

void lsq_add_stencil(const Mesh& mesh, const GridGeometry& geo, const NodeStencil& stencil, const PrimitiveField& prim,
                     GradientField& grad) {
  for (CellIdx i = 0; i < mesh.n_owned; ++i) grad.g[i] = stencil_sums(geo, stencil, prim, i);
}

void lsq_add_interior(const Mesh& mesh, const LsqMatrices& lsq, const PrimitiveField& prim, FaceIdx begin, FaceIdx end,
                      GradientField& grad) {
  const FaceSoA& F = mesh.faces;
  for (FaceIdx f = begin; f < end; ++f) {
    const CellIdx i = F.owner[f], j = F.neighbour[f];
    const Vec3& wd = lsq.weighted_d[f];
    const Primitive dq = difference(gather_primitive(prim, j), gather_primitive(prim, i));
    add_rhs(grad, i, wd, dq);
    add_rhs(grad, j, wd, dq);  // (-d)(-dq)
  }
}

void lsq_add_boundary(const Mesh& mesh, const GridGeometry& geo, const PrimitiveField& prim, const BoundaryData& bc,
                      const GasParams& gas, GradientField& grad) {
  const FaceSoA& F = mesh.faces;
  for (const Patch& p : mesh.patches)
    for (FaceIdx f = p.begin; f < p.end; ++f)
      add_ghost_sum(geo, f, p.kind, F.owner[f], gather_primitive(prim, F.owner[f]), bc, gas, grad);
}

void lsq_sums_of_cells(const Mesh& mesh, const GridGeometry& geo, const LsqMatrices& lsq, const CellFaces& cf,
                       const NodeStencil* stencil, const PrimitiveField& prim, const BoundaryData& bc,
                       const GasParams& gas, std::span<const CellIdx> cells, GradientField& grad) {
  const FaceSoA& F = mesh.faces;
  for (const CellIdx i : cells) {
    if (stencil != nullptr) grad.g[i] = stencil_sums(geo, *stencil, prim, i);
    else grad.g[i] = {};
    const Primitive qi = gather_primitive(prim, i);
    for (std::uint32_t k = cf.offset[i]; k < cf.offset[i + 1]; ++k) {  // by face index, as the face loops
      const FaceIdx f = cf.faces[k];
      if (cf.across[k] == CellFaces::boundary)
        add_ghost_sum(geo, f, cf.kind[f - F.n_interior], i, qi, bc, gas, grad);
      else if (stencil == nullptr)
        add_rhs(grad, i, lsq.weighted_d[f], difference(gather_primitive(prim, F.neighbour[f]), gather_primitive(prim, F.owner[f])));
    }
  }
}

void lsq_solve(const Mesh& mesh, const LsqMatrices& lsq, GradientField& grad) {
  for (CellIdx i = 0; i < mesh.n_owned; ++i) lsq_solve_cell(lsq, i, grad.g[i]);
}

void lsq_solve_cells(const LsqMatrices& lsq, std::span<const CellIdx> cells, GradientField& grad) {
  for (const CellIdx i : cells) lsq_solve_cell(lsq, i, grad.g[i]);
}

void lsq_add_boundary_and_solve(const Mesh& mesh, const GridGeometry& geo, const LsqMatrices& lsq,
                                const PrimitiveField& prim, const BoundaryData& bc, const GasParams& gas,
                                GradientField& grad) {
  lsq_add_boundary(mesh, geo, prim, bc, gas, grad);
  lsq_solve(mesh, lsq, grad);
}

void least_squares_gradients(const Mesh& mesh, const GridGeometry& geo, const LsqMatrices& lsq, const PrimitiveField& prim,
                             const BoundaryData& bc, const GasParams& gas, GradientField& grad) {
  grad.fill_zero();
  lsq_add_interior(mesh, lsq, prim, 0, mesh.faces.n_interior, grad);
  lsq_add_boundary_and_solve(mesh, geo, lsq, prim, bc, gas, grad);
}

}  // namespace flightsim::solver
