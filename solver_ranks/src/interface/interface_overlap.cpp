// SPDX-License-Identifier: MIT
#include "interface/interface_overlap.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <numeric>
#include <sstream>
#include <span>

namespace flightsim::solver {

namespace {

constexpr double two_pi = 2.0 * std::numbers::pi;
constexpr std::uint32_t not_visited = std::numeric_limits<std::uint32_t>::max();

void check_same_surface(const InterfaceSide& inner, const InterfaceSide& outer) {
  const RevolutionSurface& a = inner.surface();
  const RevolutionSurface& b = outer.surface();
  const double tol = std::max(inner.tolerance(), outer.tolerance());
  const double angle_tol = tol / a.radius;
  // Same axis but another azimuth origin (e1) would turn one side by a constant: refuse it too.
  const bool same = norm(a.origin - b.origin) <= tol && norm(a.axis - b.axis) <= angle_tol &&
                    norm(inner.e1() - outer.e1()) <= angle_tol && std::abs(a.radius - b.radius) <= tol &&
                    std::abs(a.s_min - b.s_min) <= tol && std::abs(a.s_max - b.s_max) <= tol;
  if (same) return;
  auto show = [](std::ostringstream& m, const char* side, const RevolutionSurface& s) {
    m << side << ": origin (" << s.origin.x << ", " << s.origin.y << ", " << s.origin.z << "), axis (" << s.axis.x
      << ", " << s.axis.y << ", " << s.axis.z << "), radius " << s.radius << ", s in [" << s.s_min << ", "
      << s.s_max << "]";
  };
  std::ostringstream m;
  m << "compute_overlap: " << inner.name() << " and " << outer.name()
    << " expected on the same surface of revolution (within " << tol << "); ";
  show(m, inner.name().c_str(), a);
  m << "; ";
  show(m, outer.name().c_str(), b);
  throw InterfaceError(m.str());
}

// A multiple of `grid`, a power of two far above the coordinates' last bit: subtracting it is
// then exact (except within `grid` of zero, where the error is already at the last bit of a
// face's size), so edges that two faces share stay shared in the local frame.
Point2 snapped(const Point2& p, double grid) noexcept {
  return {grid * std::nearbyint(p.u / grid), grid * std::nearbyint(p.v / grid)};
}

}  // namespace

InterfaceOverlap compute_overlap(const InterfaceSide& inner, const InterfaceSide& outer, double phi,
                                 OverlapSearch search) {
  InterfaceOverlap out;
  OverlapScratch scratch;
  compute_overlap(inner, outer, phi, out, scratch, search);
  return out;
}

void compute_overlap(const InterfaceSide& inner, const InterfaceSide& outer, double phi, InterfaceOverlap& out,
                     OverlapScratch& scratch, OverlapSearch search) {
  check_same_surface(inner, outer);
  if (!std::isfinite(phi)) {
    std::ostringstream m;
    m << "compute_overlap: finite angle phi expected, got " << phi;
    throw InterfaceError(m.str());
  }
  const std::size_t n_inner = inner.face_count(), n_outer = outer.face_count();
  out.pieces.clear();
  auto describe = [](const InterfaceSide& side, std::vector<double>& area, std::vector<SurfacePart>& part,
                     std::vector<double>& uncovered) {
    area.resize(side.face_count()), part.resize(side.face_count()), uncovered.resize(side.face_count());
    for (std::size_t f = 0; f < side.face_count(); ++f) area[f] = side.param_area(f), part[f] = side.part(f);
  };
  describe(inner, out.inner_param_area, out.inner_part, out.inner_uncovered);
  describe(outer, out.outer_param_area, out.outer_part, out.outer_uncovered);
  // A face of one mesh meets a few faces of the other: about 6 to 10 for similar sizes.
  out.pieces.reserve(8 * std::max(n_inner, n_outer));

  // fmod is exact, so phi and phi + 2 pi differ here only by the rounding of the sum.
  double phi_turn = std::fmod(phi, two_pi);
  if (phi_turn < 0.0) phi_turn += two_pi;
  const double radius = inner.surface().radius;
  const double shift = radius * phi_turn;  // side: u -> u + R phi
  const double c = std::cos(phi_turn), s = std::sin(phi_turn);
  const double period = inner.period();
  const double grid = std::ldexp(1.0, std::ilogb(4.0 * period) - 24);

  std::vector<std::uint32_t>& stamp = scratch.marks;
  std::vector<std::uint32_t>& candidates = scratch.candidates;
  stamp.assign(n_outer, not_visited);
  candidates.reserve(64);
  Polygon2 work_a, work_b;
  for (std::size_t i = 0; i < n_inner; ++i) {
    const SurfacePart part = inner.part(i);
    const std::span<const Point2> poly = inner.polygon(i);
    Polygon2 moved;
    moved.n = poly.size();
    if (part == SurfacePart::side) {
      for (std::size_t k = 0; k < moved.n; ++k) moved.p[k] = {poly[k].u + shift, poly[k].v};
      // Back to the first vertex in [0, 2 pi R), where the outer side's faces start.
      const double turns = std::floor(moved.p[0].u / period);
      for (std::size_t k = 0; k < moved.n; ++k) moved.p[k].u -= turns * period;
    } else {
      for (std::size_t k = 0; k < moved.n; ++k)
        moved.p[k] = {c * poly[k].u - s * poly[k].v, s * poly[k].u + c * poly[k].v};
    }
    Box2 box{moved.p[0].u, moved.p[0].v, moved.p[0].u, moved.p[0].v};
    for (std::size_t k = 1; k < moved.n; ++k) {
      box.u0 = std::min(box.u0, moved.p[k].u);
      box.u1 = std::max(box.u1, moved.p[k].u);
      box.v0 = std::min(box.v0, moved.p[k].v);
      box.v1 = std::max(box.v1, moved.p[k].v);
    }
    // Clip in a frame local to the face: the shoelace round-off then scales with the face.
    const Point2 ref = snapped(moved.p[0], grid);
    Polygon2 local = moved;
    for (std::size_t k = 0; k < local.n; ++k) local.p[k] = local.p[k] - ref;

    candidates.clear();
    if (search == OverlapSearch::binned) {
      const auto stamp_i = static_cast<std::uint32_t>(i);
      outer.bins(part).visit(box, [&](std::uint32_t f) {
        if (stamp[f] == stamp_i) return;
        stamp[f] = stamp_i;
        candidates.push_back(f);
      });
    } else {
      const auto all = outer.faces_on(part);
      candidates.assign(all.begin(), all.end());
    }

    // Side faces are periodic in u: an outer face may meet this one one turn over or back.
    const int images = part == SurfacePart::side ? 1 : 0;
    const double area_i = inner.param_area(i);
    std::size_t n_pieces_i = 0;
    for (const std::uint32_t f : candidates) {
      const std::span<const Point2> other = outer.polygon(f);
      const Box2& other_box = outer.box(f);
      double area = 0.0;
      for (int image = -images; image <= images; ++image) {
        const double offset = image * period;
        if (!overlaps(box, {other_box.u0 + offset, other_box.v0, other_box.u1 + offset, other_box.v1})) continue;
        std::array<Point2, 4> clip{};
        for (std::size_t k = 0; k < other.size(); ++k) clip[k] = {other[k].u + offset - ref.u, other[k].v - ref.v};
        area += signed_area(clip_convex(local, clip.data(), other.size(), work_a, work_b));
      }
      if (!(area > negligible_overlap * std::min(area_i, outer.param_area(f)))) continue;
      out.pieces.push_back({static_cast<std::uint32_t>(i), f, area});
      ++n_pieces_i;
    }
    // A few pieces per face, in bin order: sorted by outer face here, and summed only then, so
    // that both searches give the same numbers.
    const auto first_piece = out.pieces.end() - static_cast<std::ptrdiff_t>(n_pieces_i);
    std::sort(first_piece, out.pieces.end(),
              [](const OverlapPiece& a, const OverlapPiece& b) { return a.outer < b.outer; });
    double covered = 0.0;
    for (auto p = first_piece; p != out.pieces.end(); ++p) covered += p->area;
    out.inner_uncovered[i] = 1.0 - covered / area_i;
  }
  std::vector<double>& covered = scratch.sums;
  covered.assign(n_outer, 0.0);
  for (const OverlapPiece& p : out.pieces) covered[p.outer] += p.area;
  for (std::size_t j = 0; j < n_outer; ++j) out.outer_uncovered[j] = 1.0 - covered[j] / out.outer_param_area[j];
}

std::vector<double> weights_inner(const InterfaceOverlap& overlap) {
  std::vector<double> w;
  weights_inner(overlap, w);
  return w;
}

void weights_inner(const InterfaceOverlap& overlap, std::vector<double>& w) {
  const auto& pieces = overlap.pieces;
  w.resize(pieces.size());
  // Pieces are sorted by inner face: one run per face.
  for (std::size_t first = 0; first < pieces.size();) {
    std::size_t last = first;
    double sum = 0.0;
    for (; last < pieces.size() && pieces[last].inner == pieces[first].inner; ++last) sum += pieces[last].area;
    for (std::size_t p = first; p < last; ++p) w[p] = pieces[p].area / sum;
    first = last;
  }
}

std::vector<double> weights_outer(const InterfaceOverlap& overlap) {
  std::vector<double> w;
  OverlapScratch scratch;
  weights_outer(overlap, w, scratch);
  return w;
}

void weights_outer(const InterfaceOverlap& overlap, std::vector<double>& w, OverlapScratch& scratch) {
  std::vector<double>& sum = scratch.sums;
  sum.assign(overlap.outer_param_area.size(), 0.0);
  for (const OverlapPiece& p : overlap.pieces) sum[p.outer] += p.area;
  w.resize(overlap.pieces.size());
  for (std::size_t p = 0; p < w.size(); ++p) w[p] = overlap.pieces[p].area / sum[overlap.pieces[p].outer];
}

std::vector<std::uint32_t> overlap_components(const InterfaceOverlap& overlap) {
  std::vector<std::uint32_t> id;
  OverlapScratch scratch;
  overlap_components(overlap, id, scratch);
  return id;
}

void overlap_components(const InterfaceOverlap& overlap, std::vector<std::uint32_t>& id, OverlapScratch& scratch) {
  const std::size_t n_in = overlap.inner_param_area.size(), n = n_in + overlap.outer_param_area.size();
  std::vector<std::uint32_t>& root = scratch.marks;
  root.resize(n);
  std::iota(root.begin(), root.end(), 0u);
  auto find = [&](std::uint32_t a) {
    while (root[a] != a) a = root[a] = root[root[a]];
    return a;
  };
  for (const OverlapPiece& piece : overlap.pieces) {
    const std::uint32_t a = find(piece.inner), b = find(static_cast<std::uint32_t>(n_in + piece.outer));
    if (a != b) root[std::max(a, b)] = std::min(a, b);
  }
  constexpr std::uint32_t unnumbered = std::numeric_limits<std::uint32_t>::max();
  std::vector<std::uint32_t>& number = scratch.candidates;
  number.assign(n, unnumbered);
  id.resize(n);
  std::uint32_t next = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint32_t r = find(static_cast<std::uint32_t>(i));
    if (number[r] == unnumbered) number[r] = next++;
    id[i] = number[r];
  }
}

}  // namespace flightsim::solver
