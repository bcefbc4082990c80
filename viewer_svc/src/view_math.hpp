// SPDX-License-Identifier: MIT
// Quaternion and 4x4 matrix helpers (over the one Vec3) for the scene (double for geometry,
// float column-major matrices for GL). Frames as DESIGN §4: x forward, y up, z starboard.
#pragma once

#include "geometry/vec3.hpp"
#include <array>
#include <cmath>

namespace flightsim::viewer {

struct Quat { double w = 1.0, x = 0.0, y = 0.0, z = 0.0; };  // body -> inertial, scalar first
using Mat4 = std::array<float, 16>;                         // column-major (GL)

// v' = q v q*
constexpr Vec3 rotate(const Quat& q, const Vec3& v) {
  const Vec3 u{q.x, q.y, q.z};
  const Vec3 t = 2.0 * cross(u, v);
  return v + q.w * t + cross(u, t);
}

// Rotation by `angle_rad` about the unit `axis` (right-handed).
inline Quat axis_angle(const Vec3& axis, double angle_rad) {
  const double s = std::sin(0.5 * angle_rad);
  return {std::cos(0.5 * angle_rad), s * axis[0], s * axis[1], s * axis[2]};
}

inline Mat4 multiply(const Mat4& a, const Mat4& b) {
  Mat4 c{};
  for (int col = 0; col < 4; ++col)
    for (int row = 0; row < 4; ++row) {
      float s = 0.0f;
      for (int k = 0; k < 4; ++k) s += a[k * 4 + row] * b[col * 4 + k];
      c[col * 4 + row] = s;
    }
  return c;
}

// Model matrix of a rigid pose: x_inertial = R(q) x_body + position.
inline Mat4 pose_matrix(const Vec3& position, const Quat& q) {
  const Vec3 ex = rotate(q, {1, 0, 0}), ey = rotate(q, {0, 1, 0}), ez = rotate(q, {0, 0, 1});
  return {static_cast<float>(ex[0]), static_cast<float>(ex[1]), static_cast<float>(ex[2]), 0.0f,
          static_cast<float>(ey[0]), static_cast<float>(ey[1]), static_cast<float>(ey[2]), 0.0f,
          static_cast<float>(ez[0]), static_cast<float>(ez[1]), static_cast<float>(ez[2]), 0.0f,
          static_cast<float>(position[0]), static_cast<float>(position[1]), static_cast<float>(position[2]), 1.0f};
}

// Two unit vectors spanning the plane normal to the unit `axis`.
inline void plane_basis(const Vec3& axis, Vec3& a, Vec3& b) {
  const Vec3 helper = std::abs(axis[0]) < 0.9 ? Vec3{1.0, 0.0, 0.0} : Vec3{0.0, 0.0, 1.0};
  a = normalized_or_zero(cross(axis, helper));
  b = cross(axis, a);
}

}  // namespace flightsim::viewer
