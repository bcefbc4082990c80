// SPDX-License-Identifier: MIT
#pragma once
// Geometry of a face polygon, triangulated as a fan about its vertex mean m. Cell volumes,
// face area vectors and swept volumes all use this one triangulation, so that for every cell
//   sum_f S_f = 0   and   sum_f dV_f = V(t1) - V(t0)
// hold to round-off (closed cells; discrete geometric conservation law).
#include "geometry/vec3.hpp"

#include <cstdint>
#include <span>

namespace flightsim::solver {

struct PolygonGeometry {
  Vec3 area_vector;  // integral of n dS; for a quad equals (p2 - p0) x (p3 - p1) / 2
  Vec3 centroid;
};

template <class PointOf>
constexpr Vec3 vertex_mean(int n, PointOf point) noexcept {
  Vec3 m{};
  for (int k = 0; k < n; ++k) m += point(k);
  return (1.0 / n) * m;
}

// point(k) returns vertex k; vertices ordered by the right-hand rule about the normal.
template <class PointOf>
constexpr PolygonGeometry polygon_geometry(int n, PointOf point) noexcept {
  if (n == 3) {
    const Vec3 a = point(0), b = point(1), c = point(2);
    return {0.5 * cross(b - a, c - a), (1.0 / 3.0) * (a + b + c)};
  }
  const Vec3 m = vertex_mean(n, point);
  Vec3 s{}, weighted{};
  double total = 0.0;
  Vec3 tri[8];
  for (int k = 0; k < n; ++k) tri[k] = 0.5 * cross(point(k) - m, point((k + 1) % n) - m), s += tri[k];
  for (int k = 0; k < n; ++k) {
    const double w = dot(tri[k], s);  // projected area: positive for non-folded faces
    weighted += w * ((1.0 / 3.0) * (m + point(k) + point((k + 1) % n)));
    total += w;
  }
  return {s, total > 0.0 ? (1.0 / total) * weighted : m};
}

// Volume swept by a flat triangle whose vertices move linearly from a0,b0,c0 to a1,b1,c1: the
// integral over tau in [0,1] of d·S(tau) with d the mean vertex displacement (exact: for a
// linear velocity field on a flat triangle, the flux is mean velocity times area vector) and
// S(tau) quadratic in tau, integrated exactly by Simpson's rule.
constexpr double triangle_swept_volume(const Vec3& a0, const Vec3& b0, const Vec3& c0, const Vec3& a1,
                                       const Vec3& b1, const Vec3& c1) noexcept {
  const Vec3 am = 0.5 * (a0 + a1), bm = 0.5 * (b0 + b1), cm = 0.5 * (c0 + c1);
  const Vec3 s0 = cross(b0 - a0, c0 - a0), s1 = cross(b1 - a1, c1 - a1), sm = cross(bm - am, cm - am);
  const Vec3 s_mean = (1.0 / 12.0) * (s0 + 4.0 * sm + s1);  // includes the 1/2 of the area vector
  const Vec3 d = (1.0 / 3.0) * ((a1 - a0) + (b1 - b0) + (c1 - c0));
  return dot(d, s_mean);
}

// Swept volume of a polygon (fan about the moving vertex mean), positive when moving along S.
template <class P0, class P1>
constexpr double polygon_swept_volume(int n, P0 p0, P1 p1) noexcept {
  if (n == 3) return triangle_swept_volume(p0(0), p0(1), p0(2), p1(0), p1(1), p1(2));
  const Vec3 m0 = vertex_mean(n, p0), m1 = vertex_mean(n, p1);
  double v = 0.0;
  for (int k = 0; k < n; ++k) {
    const int j = (k + 1) % n;
    v += triangle_swept_volume(m0, p0(k), p0(j), m1, p1(k), p1(j));
  }
  return v;
}

}  // namespace flightsim::solver
