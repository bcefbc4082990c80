// SPDX-License-Identifier: MIT
#include "assembly/wall_forces.hpp"

namespace flightsim::solver {

void wall_forces(const Mesh& mesh, const GridGeometry& geo, const PrimitiveField& prim, const GradientField& grad,
                 const BoundaryData& bc, const SchemeParams& prm, const RigidPose& pose, const Vec3& cg_inertial,
                 std::span<PatchForce> out, std::span<Vec3> face_force) {
  const GasParams gas{prm.roe.gamma};
  const Rotation r = rotation_of(pose.attitude);
  auto to_body = [&](const Vec3& v) { return apply_transposed(r, v); };
  for (std::size_t k = 0; k < mesh.patches.size(); ++k) {
    const Patch& p = mesh.patches[k];
    PatchForce pf{};
    if (p.kind == BoundaryKind::wall) {
      for (FaceIdx f = p.begin; f < p.end; ++f) {
        const CellIdx i = mesh.faces.owner[f];
        const FaceFrame fr = face_frame(geo, f);
        const Primitive qi = gather_primitive(prim, i);
        const Vec3 xf{geo.fx[f], geo.fy[f], geo.fz[f]};
        Primitive left = prm.reconstruction == Reconstruction::first_order
                             ? qi
                             : muscl_face_state(qi, gather_gradient(grad, i), xf - Vec3{geo.cx[i], geo.cy[i], geo.cz[i]});
        if (!admissible(left)) left = qi;  // as in the residual
        const FaceFlux flux = roe_flux(left, ghost_state(p.kind, f, left, fr, bc, gas), fr, prm.roe);
        const Vec3 fo{flux.f.rho_u, flux.f.rho_v, flux.f.rho_w};
        if (!face_force.empty()) face_force[f - mesh.faces.n_interior] = fo;
        pf.force_inertial += fo;
        pf.moment_inertial += cross(xf - cg_inertial, fo);
      }
      pf.force_body = to_body(pf.force_inertial);
      pf.moment_body = to_body(pf.moment_inertial);
    }
    out[k] = pf;
  }
}

}  // namespace flightsim::solver
