// SPDX-License-Identifier: MIT
#pragma once
// One side of a sliding interface on a surface of revolution (a cylinder with flat caps):
// each face classified once (side or cap), mapped to its part's parameter plane at phi = 0 and
// binned for the overlap search (interface_overlap.hpp).
//   side:  (u, v) = (R theta, s), theta in the basis (e1, e2), unwrapped per face
//   caps:  (u, v) = ((x - o) . e1, (x - o) . e2)
// with s = (x - o) . axis and e1 x e2 = axis, so turning by phi about the axis (right-handed)
// is the shift u += R phi on the side and a rotation by phi on the caps: exact, no 3-D
// rotation and no accumulated round-off.
#include "interface/face_bins.hpp"
#include "interface/polygon_clip.hpp"
#include "geometry/vec3.hpp"

#include <array>
#include <cstdint>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace flightsim::solver {

// Cylinder side of radius `radius` about the line (origin, axis), between the flat caps at
// axial coordinates s_min < s_max (s = (x - origin) . axis). The axis is normalised on use.
struct RevolutionSurface {
  Vec3 origin;
  Vec3 axis;
  double radius = 0.0;
  double s_min = 0.0;
  double s_max = 0.0;
};

// One side's faces (convex polygons of 3 or 4 nodes) in the common frame.
struct InterfaceFaces {
  std::vector<Vec3> nodes;
  std::vector<std::uint32_t> offset;  // n_faces + 1, CSR into face_nodes
  std::vector<std::uint32_t> face_nodes;
};

enum class SurfacePart : std::uint8_t { side, cap_min, cap_max };
inline constexpr std::size_t surface_part_count = 3;

class InterfaceError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class InterfaceSide {
 public:
  // A node lies on a part when it is within relative_tolerance * radius of it; rim nodes within
  // that distance of a cap plane get s = s_min or s_max exactly, so that the side faces of
  // both sides tile the same rectangle [0, 2 pi R) x [s_min, s_max]. `name` ("inner",
  // "outer") prefixes error messages. Throws InterfaceError naming the face and what was found.
  InterfaceSide(const RevolutionSurface& surface, const InterfaceFaces& faces, double relative_tolerance = 1e-6,
                std::string_view name = "interface side");

  [[nodiscard]] const RevolutionSurface& surface() const noexcept { return surface_; }  // unit axis
  [[nodiscard]] Vec3 e1() const noexcept { return e1_; }
  [[nodiscard]] Vec3 e2() const noexcept { return e2_; }
  [[nodiscard]] double tolerance() const noexcept { return tolerance_; }     // a length
  [[nodiscard]] double period() const noexcept { return period_; }           // 2 pi R
  [[nodiscard]] const std::string& name() const noexcept { return name_; }

  [[nodiscard]] std::size_t face_count() const noexcept { return part_.size(); }
  [[nodiscard]] SurfacePart part(std::size_t f) const noexcept { return part_[f]; }
  [[nodiscard]] double param_area(std::size_t f) const noexcept { return area_[f]; }
  // Counter-clockwise in the part's parameter plane, at phi = 0. Side faces: the first vertex
  // has u in [0, 2 pi R), the others within half a turn of it.
  [[nodiscard]] std::span<const Point2> polygon(std::size_t f) const noexcept {
    return {points_.data() + offset_[f], points_.data() + offset_[f + 1]};
  }
  [[nodiscard]] const Box2& box(std::size_t f) const noexcept { return box_[f]; }
  [[nodiscard]] std::span<const std::uint32_t> faces_on(SurfacePart p) const noexcept {
    return faces_on_[static_cast<std::size_t>(p)];
  }
  [[nodiscard]] const FaceBins& bins(SurfacePart p) const noexcept { return bins_[static_cast<std::size_t>(p)]; }

 private:
  void classify(const InterfaceFaces& faces);
  void build_bins();

  RevolutionSurface surface_;
  Vec3 e1_, e2_;
  double tolerance_ = 0.0;
  double period_ = 0.0;
  std::string name_;

  std::vector<SurfacePart> part_;
  std::vector<double> area_;
  std::vector<std::uint32_t> offset_;
  std::vector<Point2> points_;
  std::vector<Box2> box_;
  std::array<std::vector<std::uint32_t>, surface_part_count> faces_on_;
  std::array<FaceBins, surface_part_count> bins_;
};

}  // namespace flightsim::solver
