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

// Each of `patches`' loads from the gauge pressure p - p_inf, in SI, body axes, six values a
// patch (fx, fy, fz, mx, my, mz about the pose's origin): an airframe part is an open surface,
// and the free stream's pressure over it, which sums to zero only over the closed airframe, is
// no load of the air's doing. This rank's share; `walls` as wall_forces gives them.
[[nodiscard]] std::vector<double> gauge_patch_loads(const Mesh& mesh, const GridGeometry& geo,
                                                    std::span<const PatchForce> walls, std::span<const std::size_t> patches,
                                                    const RigidPose& pose, const ReferenceScales& scales);

}  // namespace flightsim::solver
