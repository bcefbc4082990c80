// SPDX-License-Identifier: MIT
#pragma once
// Convex polygons in a surface's parameter plane: area by the shoelace formula,
// A = 1/2 sum_k (p_k - p_0) x (p_{k+1} - p_0), and the intersection of two convex polygons by
// Sutherland-Hodgman clipping (Sutherland & Hodgman, CACM 17(1), 1974). Fixed capacity, no
// allocation: a kernel for the sliding-interface overlap search.
#include <array>
#include <cstddef>

namespace flightsim::solver {

struct Point2 {
  double u = 0.0, v = 0.0;
};

constexpr Point2 operator-(const Point2& a, const Point2& b) noexcept { return {a.u - b.u, a.v - b.v}; }
constexpr double cross(const Point2& a, const Point2& b) noexcept { return a.u * b.v - a.v * b.u; }

// A convex n-gon clipped by a convex m-gon has at most n + m vertices; faces have at most 4.
inline constexpr std::size_t max_clip_vertices = 16;

struct Polygon2 {
  std::array<Point2, max_clip_vertices> p{};
  std::size_t n = 0;
};

// Signed area, positive for counter-clockwise order. Taken about the first vertex so that
// the round-off scales with the polygon's size, not with its distance from the origin.
constexpr double signed_area(const Point2* p, std::size_t n) noexcept {
  double twice = 0.0;
  for (std::size_t k = 1; k + 1 < n; ++k) twice += cross(p[k] - p[0], p[k + 1] - p[0]);
  return 0.5 * twice;
}
constexpr double signed_area(const Polygon2& poly) noexcept { return signed_area(poly.p.data(), poly.n); }

// The part of `in` left of (or on) a line a -> b into `out`, given side[k] = (b - a) x (p_k - a)
// for its vertices; only out.p[0, out.n) is written. A point exactly on the line counts as inside,
// so identical polygons return themselves and edge-sharing neighbours return a degenerate
// polygon of zero area. Vertices beyond the capacity (only possible for nearly degenerate
// input) are dropped rather than written out of bounds.
constexpr void clip_by_line(const Polygon2& in, const double* side, Polygon2& out) noexcept {
  out.n = 0;
  auto emit = [&out](const Point2& q) {
    if (out.n < max_clip_vertices) out.p[out.n++] = q;
  };
  std::size_t prev = in.n - 1;
  for (std::size_t k = 0; k < in.n; prev = k++) {
    // side is linear along prev -> k; a crossing strictly between them adds its point (an
    // end exactly on the line is emitted as itself, so no vertex is doubled).
    auto crossing = [&] {
      const double t = side[prev] / (side[prev] - side[k]);
      return Point2{in.p[prev].u + t * (in.p[k].u - in.p[prev].u), in.p[prev].v + t * (in.p[k].v - in.p[prev].v)};
    };
    if (side[k] >= 0.0) {
      if (side[prev] < 0.0 && side[k] > 0.0) emit(crossing());
      emit(in.p[k]);
    } else if (side[prev] > 0.0) {
      emit(crossing());
    }
  }
}

// subject ∩ clip, both convex, clip counter-clockwise with n_clip vertices. The result is
// `subject` itself, `work_a` or `work_b`: caller-owned buffers, so that a search clipping many
// pairs copies no whole polygons. A clip line with every vertex inside is skipped; one with
// none strictly inside ends the clip with an empty polygon.
constexpr const Polygon2& clip_convex(const Polygon2& subject, const Point2* clip, std::size_t n_clip,
                                      Polygon2& work_a, Polygon2& work_b) noexcept {
  const Polygon2* in = &subject;
  Polygon2* out = &work_a;
  std::array<double, max_clip_vertices> side{};
  for (std::size_t e = 0; e < n_clip && in->n > 0; ++e) {
    const Point2 a = clip[e];
    const Point2 edge = clip[(e + 1) % n_clip] - a;
    bool any_inside = false, any_outside = false;
    for (std::size_t k = 0; k < in->n; ++k) {
      side[k] = cross(edge, in->p[k] - a);
      any_inside = any_inside || side[k] > 0.0;
      any_outside = any_outside || side[k] < 0.0;
    }
    if (!any_outside) continue;
    if (!any_inside) {
      out->n = 0;
      return *out;
    }
    clip_by_line(*in, side.data(), *out);
    in = out;
    out = out == &work_a ? &work_b : &work_a;
  }
  return *in;
}

constexpr Polygon2 clip_convex(const Polygon2& subject, const Point2* clip, std::size_t n_clip) noexcept {
  Polygon2 a, b;
  return clip_convex(subject, clip, n_clip, a, b);
}

}  // namespace flightsim::solver
