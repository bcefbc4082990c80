// SPDX-License-Identifier: MIT
#include "flight/part_loads.hpp"

namespace flightsim::solver {

std::vector<PartLoad> part_loads(const Mesh& mesh, std::span<const PatchForce> walls, std::span<const int> patch_rotor,
                                 std::span<const std::string> rotor_names, std::span<const RotorLoad> rotors,
                                 const RigidPose& pose, const ReferenceScales& scales) {
  const double f = scales.force_n(), m = scales.moment_nm();
  std::vector<PartLoad> out;
  for (std::size_t k = 0; k < mesh.patches.size(); ++k) {
    if (mesh.patches[k].kind != BoundaryKind::wall || (k < patch_rotor.size() && patch_rotor[k] >= 0)) continue;
    out.push_back({.part = mesh.patches[k].name, .force_body_n = f * walls[k].force_body,
                   .moment_body_nm = m * walls[k].moment_body, .force_inertial_n = f * walls[k].force_inertial,
                   .moment_inertial_nm = m * walls[k].moment_inertial});
  }
  const Rotation rot = rotation_of(pose.attitude);
  for (std::size_t i = 0; i < rotors.size() && i < rotor_names.size(); ++i)
    out.push_back({.part = rotor_names[i], .force_body_n = f * rotors[i].force_body,
                   .moment_body_nm = m * rotors[i].moment_body, .force_inertial_n = f * apply(rot, rotors[i].force_body),
                   .moment_inertial_nm = m * apply(rot, rotors[i].moment_body)});
  return out;
}

std::vector<double> gauge_patch_loads(const Mesh& mesh, const GridGeometry& geo, std::span<const PatchForce> walls,
                                      std::span<const std::size_t> patches, const RigidPose& pose,
                                      const ReferenceScales& scales) {
  const double f = scales.force_n(), m = scales.moment_nm(), p_inf = scales.p_inf();
  const Rotation rot = rotation_of(pose.attitude);
  std::vector<double> out;
  out.reserve(6 * patches.size());
  for (const std::size_t k : patches) {
    Vec3 area{}, area_moment{};  // sum n A and sum (x_f - x_cg) x n A, inertial
    for (FaceIdx face = mesh.patches[k].begin; face < mesh.patches[k].end; ++face) {
      const Vec3 a = geo.area[face] * Vec3{geo.nx[face], geo.ny[face], geo.nz[face]};
      area += a;
      area_moment += cross(Vec3{geo.fx[face], geo.fy[face], geo.fz[face]} - pose.translation, a);
    }
    const Vec3 force = walls[k].force_body - p_inf * apply_transposed(rot, area);
    const Vec3 moment = walls[k].moment_body - p_inf * apply_transposed(rot, area_moment);
    for (const double v : {f * force.x, f * force.y, f * force.z, m * moment.x, m * moment.y, m * moment.z})
      out.push_back(v);
  }
  return out;
}

}  // namespace flightsim::solver
