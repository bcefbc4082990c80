// SPDX-License-Identifier: MIT
#include "frames/euler_angles.hpp"

#include <cmath>

namespace flightsim::frames {
namespace {

// Below this |cos θ| the roll and yaw formulas lose all accuracy (error ~ ε / |cos θ|)
// while treating the attitude as locked costs ~ |cos θ|; √ε balances the two.
constexpr double gimbal_lock_cos = 1.5e-8;

}  // namespace

EulerAngles euler_angles(const Eigen::Quaterniond& q) {
  // With R = R_y(ψ) R_z(θ) R_x(φ):
  //   R10 = sin θ,  R11 = cos θ cos φ,  R12 = −cos θ sin φ,  R00 = cos ψ cos θ,  R20 = −sin ψ cos θ.
  const Eigen::Matrix3d r = q.toRotationMatrix();
  const double cos_pitch = std::hypot(r(0, 0), r(2, 0));
  EulerAngles a;
  a.pitch_rad = std::atan2(r(1, 0), cos_pitch);
  if (cos_pitch > gimbal_lock_cos) {
    a.roll_rad = std::atan2(-r(1, 2), r(1, 1));
    a.yaw_rad = std::atan2(-r(2, 0), r(0, 0));
  } else {
    // θ = ±π/2: R21 = sin(ψ ± φ), R22 = cos(ψ ± φ) (upper sign for θ = +π/2); take φ = 0.
    a.roll_rad = 0.0;
    a.yaw_rad = std::atan2(std::copysign(1.0, r(1, 0)) * r(2, 1), r(2, 2));
  }
  return a;
}

Eigen::Quaterniond from_euler_angles(const EulerAngles& a) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(a.yaw_rad, Eigen::Vector3d::UnitY()) *
                            Eigen::AngleAxisd(a.pitch_rad, Eigen::Vector3d::UnitZ()) *
                            Eigen::AngleAxisd(a.roll_rad, Eigen::Vector3d::UnitX()));
}

}  // namespace flightsim::frames
