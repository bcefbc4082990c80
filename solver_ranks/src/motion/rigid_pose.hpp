// SPDX-License-Identifier: MIT
#pragma once
// Pose of a rigid zone: x_inertial = translation + R(attitude) x_zone, attitude a unit quaternion.
#include "geometry/vec3.hpp"

#include <cmath>

namespace flightsim::solver {

struct Quaternion {
  double w = 1.0, x = 0.0, y = 0.0, z = 0.0;
};

constexpr Quaternion operator*(const Quaternion& a, const Quaternion& b) noexcept {
  return {a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z, a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y,
          a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x, a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w};
}

// Rotation by angle_rad about a (not necessarily unit) axis.
inline Quaternion axis_angle(const Vec3& axis, double angle_rad) noexcept {
  const Vec3 u = (1.0 / norm(axis)) * axis;
  const double s = std::sin(0.5 * angle_rad);
  return {std::cos(0.5 * angle_rad), s * u.x, s * u.y, s * u.z};
}

// Rotation matrix rows of a unit quaternion.
struct Rotation {
  Vec3 r0, r1, r2;
};

constexpr Rotation rotation_of(const Quaternion& q) noexcept {
  const double w = q.w, x = q.x, y = q.y, z = q.z;
  return {{1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)},
          {2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)},
          {2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)}};
}

constexpr Vec3 apply(const Rotation& r, const Vec3& v) noexcept { return {dot(r.r0, v), dot(r.r1, v), dot(r.r2, v)}; }
// R^T v: inertial to body components.
constexpr Vec3 apply_transposed(const Rotation& r, const Vec3& v) noexcept {
  return {r.r0.x * v.x + r.r1.x * v.y + r.r2.x * v.z, r.r0.y * v.x + r.r1.y * v.y + r.r2.y * v.z,
          r.r0.z * v.x + r.r1.z * v.y + r.r2.z * v.z};
}

struct RigidPose {
  Vec3 translation{};
  Quaternion attitude{};
};

// The same pose to the bit (not merely the same motion: q and -q differ here), for callers that
// keep work while a pose has not changed.
constexpr bool same_pose(const RigidPose& a, const RigidPose& b) noexcept {
  return a.translation == b.translation && a.attitude.w == b.attitude.w && a.attitude.x == b.attitude.x &&
         a.attitude.y == b.attitude.y && a.attitude.z == b.attitude.z;
}

// A child zone turned by `angle` about the line (hub, axis) of its parent's frame, the parent
// at `parent`: x = T + R_p (hub + R_a (x_child - hub)). The zone tree composes these (DESIGN §4).
inline RigidPose turned_about(const RigidPose& parent, const Vec3& hub, const Vec3& axis, double angle) noexcept {
  const Quaternion turn = axis_angle(axis, angle);
  const Vec3 shift = hub - apply(rotation_of(turn), hub);
  return {parent.translation + apply(rotation_of(parent.attitude), shift), parent.attitude * turn};
}

}  // namespace flightsim::solver
