// SPDX-License-Identifier: MIT
#pragma once
// Small Gmsh-model helpers shared by the sliding (one model per zone) and the conformal (one
// model for all zones) layouts: surface sampling, boundaries, named groups, size fields.
#include "meshgen/mesh_request.hpp"

#include <string>
#include <vector>

namespace flightsim::meshgen::detail {

// Points on a surface's underlying geometry (3 x 3 in its parameter box).
[[nodiscard]] std::vector<Vec3> sample_surface(int tag);

// On the zone's cylinder side or on one of its caps (to tol).
[[nodiscard]] bool on_zone_boundary(const RotorZoneSpec& z, const Vec3& p, double tol);
[[nodiscard]] bool on_tilt_boundary(const TiltZoneSpec& t, const Vec3& p, double tol);
// On blade k's pitch cylinder (zone.pitch set).
[[nodiscard]] bool on_pitch_boundary(const RotorZoneSpec& z, int k, const Vec3& p, double tol);

// The 2-D entities bounding a volume, sorted, each once.
[[nodiscard]] std::vector<int> boundary_surfaces(int volume);

template <class Pred>
[[nodiscard]] bool all_on(const std::vector<Vec3>& pts, Pred pred) {
  for (const Vec3& p : pts)
    if (!pred(p)) return false;
  return true;
}

// The elements of physical group (dim, tag) in the current model: one block per entity and
// element type, Gmsh's element tags and node tags (nodes per element consecutive).
struct ElementBlock {
  int type = 0;
  std::vector<std::size_t> tags, nodes;
};
[[nodiscard]] std::vector<ElementBlock> group_elements(int dim, int tag);

// A named physical group; throws GeometryError if `tags` is empty.
void physical(int dim, const std::vector<int>& tags, const std::string& name);

// Sized surfaces: h(d) = min(h_far, h0 + growth d) with d the distance to them. Returns the field.
int threshold_field(const std::vector<int>& surfaces, double h0, const MeshSizes& s);

// The smallest of the fields is the mesh size everywhere.
void set_background(const std::vector<double>& fields);

}  // namespace flightsim::meshgen::detail
