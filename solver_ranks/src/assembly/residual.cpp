// SPDX-License-Identifier: MIT
#include "assembly/residual.hpp"

namespace flightsim::solver {

namespace {

Vec3 cell_centre(const GridGeometry& g, CellIdx i) { return {g.cx[i], g.cy[i], g.cz[i]}; }
Vec3 face_centre(const GridGeometry& g, FaceIdx f) { return {g.fx[f], g.fy[f], g.fz[f]}; }
void add_gradient_term(GradientField& grad, CellIdx i, const Primitive& phi, const Vec3& s, double sign) {
  for_each_primitive(grad.g[i], phi, [&](Vec3& g, double v) { g += (sign * v) * s; });
}

Primitive blend(const Primitive& a, const Primitive& b, double wa) {
  const double wb = 1.0 - wa;
  return {wa * a.rho + wb * b.rho, wa * a.u + wb * b.u, wa * a.v + wb * b.v, wa * a.w + wb * b.w, wa * a.p + wb * b.p};
}

}  // namespace

void green_gauss_gradients(const Mesh& mesh, const GridGeometry& geo, const PrimitiveField& prim, const BoundaryData& bc,
                           const GasParams& gas, const GradientField* correction, GradientField& grad) {
  grad.fill_zero();
  const FaceSoA& F = mesh.faces;
  const PrimitiveGradient zero{};
  auto old_gradient = [&](CellIdx i) { return correction ? gather_gradient(*correction, i) : zero; };
  for (FaceIdx f = 0; f < F.n_interior; ++f) {
    const CellIdx i = F.owner[f], j = F.neighbour[f];
    const Vec3 xi = cell_centre(geo, i), xj = cell_centre(geo, j), xf = face_centre(geo, f);
    const double beta = centred_share(xf - xi, xj - xi);
    const Vec3 skew = xf - (xi + beta * (xj - xi));
    const PrimitiveGradient gi = old_gradient(i), gj = old_gradient(j);
    Primitive phi = blend(gather_primitive(prim, i), gather_primitive(prim, j), 1.0 - beta);
    phi.rho += 0.5 * dot(gi.rho + gj.rho, skew);
    phi.u += 0.5 * dot(gi.u + gj.u, skew);
    phi.v += 0.5 * dot(gi.v + gj.v, skew);
    phi.w += 0.5 * dot(gi.w + gj.w, skew);
    phi.p += 0.5 * dot(gi.p + gj.p, skew);
    const Vec3 s = geo.area[f] * Vec3{geo.nx[f], geo.ny[f], geo.nz[f]};
    add_gradient_term(grad, i, phi, s, 1.0);
    add_gradient_term(grad, j, phi, s, -1.0);
  }
  for (const Patch& p : mesh.patches)
    for (FaceIdx f = p.begin; f < p.end; ++f) {
      const CellIdx i = F.owner[f];
      const Primitive qi = gather_primitive(prim, i);
      Primitive inside = muscl_face_state(qi, old_gradient(i), face_centre(geo, f) - cell_centre(geo, i));
      if (!admissible(inside)) inside = qi;
      const Primitive phi = blend(inside, ghost_state(p.kind, f, inside, face_frame(geo, f), bc, gas), 0.5);
      add_gradient_term(grad, i, phi, geo.area[f] * Vec3{geo.nx[f], geo.ny[f], geo.nz[f]}, 1.0);
    }
  for (CellIdx i = 0; i < mesh.n_cells(); ++i) {
    const double inv_v = 1.0 / geo.volume[i];
    PrimitiveGradient& g = grad.g[i];
    g.rho = inv_v * g.rho, g.u = inv_v * g.u, g.v = inv_v * g.v, g.w = inv_v * g.w, g.p = inv_v * g.p;
  }
}

void clear_residual(Field5& res, std::vector<double>& spectral) {
  res.fill_zero();
  for (double& s : spectral) s = 0.0;
}

ResidualStats add_interior_fluxes(const Mesh& mesh, const GridGeometry& geo, const PrimitiveField& prim,
                                  const GradientField& grad, const SchemeParams& prm, FaceIdx begin, FaceIdx end,
                                  Field5& res, std::vector<double>& spectral) {
  ResidualStats stats;
  const FaceSoA& F = mesh.faces;
  const bool second = prm.reconstruction != Reconstruction::first_order;
  for (FaceIdx f = begin; f < end; ++f) {
    const CellIdx i = F.owner[f], j = F.neighbour[f];
    const Primitive qi = gather_primitive(prim, i), qj = gather_primitive(prim, j);
    const Vec3& dxi = geo.owner_offset[f];
    const Vec3& dxj = geo.neighbour_offset[f];
    Primitive left = second ? muscl_face_state(qi, gather_gradient(grad, i), dxi) : qi;
    Primitive right = second ? muscl_face_state(qj, gather_gradient(grad, j), dxj) : qj;
    if (!admissible(left) || !admissible(right)) left = qi, right = qj, ++stats.first_order_faces;
    const FaceFlux flux = roe_flux(left, right, face_frame(geo, f), prm.roe);
    add(res, i, flux.f);
    subtract(res, j, flux.f);
    const double s = flux.max_wave_speed * geo.area[f];
    spectral[i] += s;
    spectral[j] += s;
  }
  return stats;
}

ResidualStats add_boundary_fluxes(const Mesh& mesh, const GridGeometry& geo, const PrimitiveField& prim,
                                  const GradientField& grad, const BoundaryData& bc, const SchemeParams& prm,
                                  Field5& res, std::vector<double>& spectral) {
  ResidualStats stats;
  const GasParams gas{prm.roe.gamma};
  const FaceSoA& F = mesh.faces;
  for (const Patch& p : mesh.patches) {
    if (p.kind == BoundaryKind::interface && bc.interface_fluxes_by_piece) continue;  // SlidingInterfaces
    for (FaceIdx f = p.begin; f < p.end; ++f) {
      const CellIdx i = F.owner[f];
      const FaceFrame fr = face_frame(geo, f);
      const Primitive qi = gather_primitive(prim, i);
      const Vec3& dxi = geo.owner_offset[f];
      Primitive left = prm.reconstruction != Reconstruction::first_order
                           ? muscl_face_state(qi, gather_gradient(grad, i), dxi)
                           : qi;
      if (!admissible(left)) left = qi, ++stats.first_order_faces;
      const FaceFlux flux = roe_flux(left, ghost_state(p.kind, f, left, fr, bc, gas), fr, prm.roe);
      add(res, i, flux.f);
      spectral[i] += flux.max_wave_speed * geo.area[f];
    }
  }
  return stats;
}

ResidualStats convective_residual(const Mesh& mesh, const GridGeometry& geo, const PrimitiveField& prim,
                                  const GradientField& grad, const BoundaryData& bc, const SchemeParams& prm,
                                  Field5& res, std::vector<double>& spectral) {
  clear_residual(res, spectral);
  ResidualStats stats = add_interior_fluxes(mesh, geo, prim, grad, prm, 0, mesh.faces.n_interior, res, spectral);
  stats.first_order_faces += add_boundary_fluxes(mesh, geo, prim, grad, bc, prm, res, spectral).first_order_faces;
  return stats;
}

}  // namespace flightsim::solver
