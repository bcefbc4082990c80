// SPDX-License-Identifier: MIT
#pragma once
// A body state (SI) in the solver's units: the grid's pose and motion.
#include "flight/flight_types.hpp"
#include "numerics/nondim.hpp"
#include "rotor/actuator_disk.hpp"

namespace flightsim::solver {

// Pose of the body (the mesh's frame, origin at the CG).
[[nodiscard]] inline RigidPose pose_of(const BodyState& s, const ReferenceScales& scales) noexcept {
  const double l = scales.length_to_nondim(1.0);
  return {l * s.position_m, s.attitude};
}

[[nodiscard]] inline BodyMotion body_motion(const BodyState& s, const RigidPose& pose, const ReferenceScales& scales) noexcept {
  return {.pose = pose, .velocity_inertial = scales.speed_to_nondim(1.0) * s.velocity_m_s,
          .rates_body = scales.rate_to_nondim(1.0) * s.rates_rad_s};
}

}  // namespace flightsim::solver
