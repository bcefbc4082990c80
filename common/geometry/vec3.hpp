// SPDX-License-Identifier: MIT
#pragma once
// The project's one 3-vector: a value type for positions, directions, forces and moments in
// body or inertial axes (DESIGN §4: x forward, y up, z starboard). Named components for kernels,
// v[i] for code that loops over axes. Storage of many vectors is SoA (the solver's fields), not
// arrays of Vec3. The wire type (msg::Vec3, IDL) and the dynamics' Eigen vectors are converted at
// their one seam each (common/bus).
#include <cmath>
#include <cstddef>

namespace flightsim {

struct Vec3 {
  double x = 0.0, y = 0.0, z = 0.0;

  [[nodiscard]] constexpr double& operator[](std::size_t i) noexcept { return i == 0 ? x : (i == 1 ? y : z); }
  [[nodiscard]] constexpr const double& operator[](std::size_t i) const noexcept { return i == 0 ? x : (i == 1 ? y : z); }
  [[nodiscard]] static constexpr std::size_t size() noexcept { return 3; }
  friend constexpr bool operator==(const Vec3&, const Vec3&) = default;
};

[[nodiscard]] constexpr Vec3 operator+(const Vec3& a, const Vec3& b) noexcept { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
[[nodiscard]] constexpr Vec3 operator-(const Vec3& a, const Vec3& b) noexcept { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
[[nodiscard]] constexpr Vec3 operator-(const Vec3& a) noexcept { return {-a.x, -a.y, -a.z}; }
[[nodiscard]] constexpr Vec3 operator*(double s, const Vec3& a) noexcept { return {s * a.x, s * a.y, s * a.z}; }
[[nodiscard]] constexpr Vec3 operator*(const Vec3& a, double s) noexcept { return s * a; }
constexpr Vec3& operator+=(Vec3& a, const Vec3& b) noexcept { a = a + b; return a; }
constexpr Vec3& operator-=(Vec3& a, const Vec3& b) noexcept { a = a - b; return a; }
[[nodiscard]] constexpr double dot(const Vec3& a, const Vec3& b) noexcept { return a.x * b.x + a.y * b.y + a.z * b.z; }
[[nodiscard]] constexpr Vec3 cross(const Vec3& a, const Vec3& b) noexcept {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
[[nodiscard]] inline double norm(const Vec3& a) noexcept { return std::sqrt(dot(a, a)); }
// Precondition: a is not zero (geometry from validated input).
[[nodiscard]] inline Vec3 normalized(const Vec3& a) noexcept { return (1.0 / norm(a)) * a; }
// For derived directions that may degenerate (a sliver triangle's normal, a point on an axis).
[[nodiscard]] inline Vec3 normalized_or_zero(const Vec3& a) noexcept {
  const double n = norm(a);
  return n > 0.0 ? (1.0 / n) * a : Vec3{};
}

}  // namespace flightsim
