// SPDX-License-Identifier: MIT
// Euler angles for telemetry and scenario input, in the project's axes (x forward, y up,
// z starboard): roll φ about x, yaw ψ about y, pitch θ about z (DESIGN §4).
//
// Sequence (intrinsic yaw, then pitch, then roll; the aerospace 3-2-1 order mapped onto
// these axes):  R_body→inertial = R_y(ψ) · R_z(θ) · R_x(φ).
// Signs are right-handed about each axis: θ > 0 nose up (x toward +y), φ > 0 starboard
// wing down (y toward +z), ψ > 0 nose to port (x toward −z).
// Ranges: φ, ψ in (−π, π], θ in [−π/2, π/2]. At θ = ±π/2 (gimbal lock) only ψ ± φ is
// defined; euler_angles then returns φ = 0 and puts the whole angle in ψ.
#pragma once

#include <Eigen/Geometry>

namespace flightsim::frames {

struct EulerAngles {
  double roll_rad = 0.0;
  double pitch_rad = 0.0;
  double yaw_rad = 0.0;
};

// q: unit, body -> inertial.
[[nodiscard]] EulerAngles euler_angles(const Eigen::Quaterniond& q);
[[nodiscard]] Eigen::Quaterniond from_euler_angles(const EulerAngles& angles);

}  // namespace flightsim::frames
