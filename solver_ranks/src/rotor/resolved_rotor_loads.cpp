// SPDX-License-Identifier: MIT
#include "rotor/resolved_rotor_loads.hpp"

#include "mesh/raw_mesh.hpp"
#include "mesh_naming/naming.hpp"

namespace flightsim::solver {

bool is_rotor_wall(const std::string& patch, const std::string& rotor) { return mesh_naming::is_rotor_wall(patch, rotor); }

std::vector<RotorLoad> resolved_rotor_loads(const Mesh& mesh, std::span<const PatchForce> forces,
                                            std::span<const ResolvedRotor> rotors) {
  std::vector<RotorLoad> out;
  for (const ResolvedRotor& r : rotors) {
    RotorLoad load;
    bool any = false;
    for (std::size_t k = 0; k < mesh.patches.size(); ++k) {
      const Patch& p = mesh.patches[k];
      if (p.kind != BoundaryKind::wall || !is_rotor_wall(p.name, r.name)) continue;
      load.force_body += forces[k].force_body;
      load.moment_body += forces[k].moment_body;
      any = true;
    }
    if (!any) throw MeshError("resolved rotor \"" + r.name + "\": no wall patch wall_" + r.name + " or wall_" + r.name + "_* in the mesh");
    const Vec3 moment_hub = load.moment_body - cross(r.hub, load.force_body);
    load.thrust = dot(load.force_body, r.axis);
    load.torque = -r.spin * dot(moment_hub, r.axis);
    load.inplane_body = load.force_body - load.thrust * r.axis;
    out.push_back(load);
  }
  return out;
}

}  // namespace flightsim::solver
