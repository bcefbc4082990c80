// SPDX-License-Identifier: MIT
#pragma once
// The flow's loads (solver units) as named parts in SI: each wall patch that is not a rotor's
// by its name, then each rotor's load under the rotor's name. This rank's share.
#include "assembly/wall_forces.hpp"
#include "flight/flight_types.hpp"
#include "mesh/mesh.hpp"
#include "numerics/nondim.hpp"
#include "rotor/actuator_disk.hpp"

#include <span>
#include <string>
#include <vector>

namespace flightsim::solver {

// patch_rotor[k] >= 0: patch k is that rotor's wall (its load is in the rotor's part).
[[nodiscard]] std::vector<PartLoad> part_loads(const Mesh& mesh, std::span<const PatchForce> walls,
                                               std::span<const int> patch_rotor, std::span<const std::string> rotor_names,
                                               std::span<const RotorLoad> rotors, const RigidPose& pose,
                                               const ReferenceScales& scales);

}  // namespace flightsim::solver
