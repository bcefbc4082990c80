// SPDX-License-Identifier: MIT
#include "interface/interface_side.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>

namespace flightsim::solver {

namespace {

constexpr double two_pi = 2.0 * std::numbers::pi;

// A unit vector perpendicular to `axis`, fixed by the axis alone so that both sides of an
// interface get the same azimuth origin: the coordinate direction least aligned with it,
// made orthogonal.
Vec3 perpendicular_unit(const Vec3& axis) {
  const double ax = std::abs(axis.x), ay = std::abs(axis.y), az = std::abs(axis.z);
  const Vec3 helper = ax <= ay && ax <= az ? Vec3{1, 0, 0} : (ay <= az ? Vec3{0, 1, 0} : Vec3{0, 0, 1});
  const Vec3 w = helper - dot(helper, axis) * axis;
  return (1.0 / norm(w)) * w;
}

// Where a node sits relative to the surface.
struct NodeFrame {
  double s, x, y, r;
};

std::string describe(const std::string& name, std::size_t face) {
  std::ostringstream m;
  m << name << " face " << face << ": ";
  return m.str();
}

}  // namespace

InterfaceSide::InterfaceSide(const RevolutionSurface& surface, const InterfaceFaces& faces, double relative_tolerance,
                             std::string_view name)
    : surface_(surface), name_(name) {
  const double axis_length = norm(surface.axis);
  if (!(axis_length > 0.0) || !std::isfinite(axis_length) || !(surface.radius > 0.0) ||
      !std::isfinite(surface.radius) || !(surface.s_min < surface.s_max) ||
      !std::isfinite(surface.s_max - surface.s_min)) {
    std::ostringstream m;
    m << name_ << ": surface of revolution expects a non-zero axis, radius > 0 and s_min < s_max; got |axis| = "
      << axis_length << ", radius = " << surface.radius << ", s_min = " << surface.s_min
      << ", s_max = " << surface.s_max;
    throw InterfaceError(m.str());
  }
  if (!(relative_tolerance > 0.0 && relative_tolerance < 0.01)) {
    std::ostringstream m;
    m << name_ << ": relative tolerance expected in (0, 0.01), got " << relative_tolerance;
    throw InterfaceError(m.str());
  }
  surface_.axis = (1.0 / axis_length) * surface.axis;
  e1_ = perpendicular_unit(surface_.axis);
  e2_ = cross(surface_.axis, e1_);
  tolerance_ = relative_tolerance * surface.radius;
  period_ = two_pi * surface.radius;
  classify(faces);
  build_bins();
}

void InterfaceSide::classify(const InterfaceFaces& faces) {
  const std::size_t n_faces = faces.offset.empty() ? 0 : faces.offset.size() - 1;
  {
    std::ostringstream m;
    if (faces.offset.empty() || faces.offset.front() != 0 || faces.offset.back() != faces.face_nodes.size())
      m << "offsets expected to start at 0 and end at face_nodes.size() = " << faces.face_nodes.size();
    else if (n_faces >= std::numeric_limits<std::uint32_t>::max())
      m << "at most 2^32 - 2 faces expected, got " << n_faces;
    if (!m.str().empty()) throw InterfaceError(name_ + ": " + m.str());
  }
  part_.resize(n_faces);
  area_.resize(n_faces);
  box_.resize(n_faces);
  offset_ = faces.offset;
  points_.resize(faces.face_nodes.size());

  const double R = surface_.radius, tol = tolerance_;
  std::array<NodeFrame, 4> at{};
  for (std::size_t f = 0; f < n_faces; ++f) {
    const std::uint32_t first = faces.offset[f], last = faces.offset[f + 1];
    if (last < first || last > faces.face_nodes.size() || last - first < 3 || last - first > 4) {
      throw InterfaceError(describe(name_, f) + "3 or 4 nodes expected, got " +
                           (last < first || last > faces.face_nodes.size() ? std::string("offsets out of order")
                                                                           : std::to_string(last - first)));
    }
    const std::size_t n = last - first;
    bool cap_min = true, cap_max = true, side = true;
    for (std::size_t k = 0; k < n; ++k) {
      const std::uint32_t node = faces.face_nodes[first + k];
      if (node >= faces.nodes.size()) {
        throw InterfaceError(describe(name_, f) + "node index " + std::to_string(node) + " expected below " +
                             std::to_string(faces.nodes.size()));
      }
      const Vec3 d = faces.nodes[node] - surface_.origin;
      NodeFrame& a = at[k];
      a.s = dot(d, surface_.axis);
      a.x = dot(d, e1_);
      a.y = dot(d, e2_);
      a.r = std::hypot(a.x, a.y);
      cap_min = cap_min && std::abs(a.s - surface_.s_min) <= tol && a.r <= R + tol;
      cap_max = cap_max && std::abs(a.s - surface_.s_max) <= tol && a.r <= R + tol;
      side = side && std::abs(a.r - R) <= tol && a.s >= surface_.s_min - tol && a.s <= surface_.s_max + tol;
    }
    // Caps first: a cap face may have all its nodes on the rim; a side face cannot (it
    // would have no area).
    const SurfacePart part = cap_min ? SurfacePart::cap_min : cap_max ? SurfacePart::cap_max : SurfacePart::side;
    if (!cap_min && !cap_max && !side) {
      std::ostringstream m;
      m << "lies on no part of the surface; nodes at (r, s) =";
      for (std::size_t k = 0; k < n; ++k) m << " (" << at[k].r << ", " << at[k].s << ")";
      m << "; expected all on the cylinder (r = " << R << ", " << surface_.s_min << " <= s <= " << surface_.s_max
        << ") or all on one cap (s = " << surface_.s_min << " or " << surface_.s_max << ", r <= " << R
        << "), within " << tol;
      throw InterfaceError(describe(name_, f) + m.str());
    }
    part_[f] = part;

    Point2* p = points_.data() + first;
    if (part == SurfacePart::side) {
      for (std::size_t k = 0; k < n; ++k) {
        double theta = std::atan2(at[k].y, at[k].x);
        if (theta < 0.0) theta += two_pi;
        double u = R * theta;
        if (u >= period_) u = 0.0;  // theta just below zero rounded up to a full turn
        // Unwrapped relative to the first node so that the face does not straddle the seam.
        if (k > 0 && u - p[0].u > 0.5 * period_) u -= period_;
        if (k > 0 && u - p[0].u < -0.5 * period_) u += period_;
        double s = at[k].s;
        if (std::abs(s - surface_.s_min) <= tol) s = surface_.s_min;
        if (std::abs(s - surface_.s_max) <= tol) s = surface_.s_max;
        p[k] = {u, s};
      }
    } else {
      for (std::size_t k = 0; k < n; ++k) p[k] = {at[k].x, at[k].y};
    }

    // The two sides' faces have opposite normals: make every polygon counter-clockwise in
    // its parameter plane, keeping the first vertex first.
    double area = signed_area(p, n);
    if (area < 0.0) {
      std::reverse(p + 1, p + n);
      area = -area;
    }
    Box2 b{p[0].u, p[0].v, p[0].u, p[0].v};
    for (std::size_t k = 1; k < n; ++k) {
      b.u0 = std::min(b.u0, p[k].u);
      b.u1 = std::max(b.u1, p[k].u);
      b.v0 = std::min(b.v0, p[k].v);
      b.v1 = std::max(b.v1, p[k].v);
    }
    const double extent = std::max(b.u1 - b.u0, b.v1 - b.v0);
    if (part == SurfacePart::side && b.u1 - b.u0 >= 0.25 * period_) {
      std::ostringstream m;
      m << "spans " << (b.u1 - b.u0) / period_ << " of a turn; a side face expected to span less than a quarter";
      throw InterfaceError(describe(name_, f) + m.str());
    }
    // Area below 1e-10 of the box squared: collapsed (collinear nodes, repeated node).
    if (!(area > 1e-10 * extent * extent)) {
      std::ostringstream m;
      m << "degenerate in the parameter plane: area " << area << " for a face of extent " << extent;
      throw InterfaceError(describe(name_, f) + m.str());
    }
    for (std::size_t k = 0; k < n; ++k) {
      const Point2 in = p[(k + 1) % n] - p[k], out = p[(k + 2) % n] - p[(k + 1) % n];
      if (cross(in, out) < -1e-12 * extent * extent) {
        throw InterfaceError(describe(name_, f) + "convex polygon expected, turns clockwise at its node " +
                             std::to_string((k + 1) % n));
      }
    }
    area_[f] = area;
    box_[f] = b;
    faces_on_[static_cast<std::size_t>(part)].push_back(static_cast<std::uint32_t>(f));
  }
}

void InterfaceSide::build_bins() {
  const double R = surface_.radius, margin = tolerance_;
  for (std::size_t part = 0; part < surface_part_count; ++part) {
    const auto& list = faces_on_[part];
    if (list.empty()) continue;
    // Cells about the size of a face: a few candidates per query (timings are flat from
    // 0.35 to 1.5 face sizes).
    double mean_size = 0.0;
    for (const std::uint32_t f : list) mean_size += std::max(box_[f].u1 - box_[f].u0, box_[f].v1 - box_[f].v0);
    mean_size /= static_cast<double>(list.size());
    if (static_cast<SurfacePart>(part) == SurfacePart::side) {
      bins_[part] = FaceBins(box_, list, {0.0, surface_.s_min, period_, surface_.s_max}, mean_size, period_);
    } else {
      bins_[part] = FaceBins(box_, list, {-R - margin, -R - margin, R + margin, R + margin}, mean_size, 0.0);
    }
  }
}

}  // namespace flightsim::solver
