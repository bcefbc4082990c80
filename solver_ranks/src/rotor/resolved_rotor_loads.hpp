// SPDX-License-Identifier: MIT
#pragma once
// Loads of resolved rotors (issue 4): the pressure forces on each rotor's walls (the patches
// `wall_<R>*` of its zone: blades and hub), in body axes, reported like an actuator disk's
// (rotor/actuator_disk.hpp RotorLoad): force and moment about the CG, thrust along the axis,
// the shaft torque the air resists with (positive when turning forwards), the in-plane force.
// Per rank: partial sums of this rank's faces, as the forces topic carries them.
#include "assembly/wall_forces.hpp"
#include "mesh/mesh.hpp"
#include "rotor/actuator_disk.hpp"

#include <span>
#include <string>
#include <vector>

namespace flightsim::solver {

struct ResolvedRotor {
  std::string name;   // R of the patches wall_<R>*
  Vec3 hub, axis;     // body axes from the CG; axis unit, thrust positive along it
  int spin = 1;       // +1: turning right-handed about the axis
};

// A wall patch of rotor `rotor`: wall_<R> or wall_<R>_..., not wall_<R>X of a rotor named R + X.
[[nodiscard]] bool is_rotor_wall(const std::string& patch, const std::string& rotor);

// Throws MeshError if a rotor has no wall patch (with an exchange: on no rank).
[[nodiscard]] std::vector<RotorLoad> resolved_rotor_loads(const Mesh& mesh, std::span<const PatchForce> forces,
                                                          std::span<const ResolvedRotor> rotors);

}  // namespace flightsim::solver
