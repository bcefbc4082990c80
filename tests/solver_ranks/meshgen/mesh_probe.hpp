// SPDX-License-Identifier: MIT
#pragma once
// Independent checks of a generated .msh, straight from the Gmsh API (not from meshgen's own
// inventory): per-zone tetrahedra, their boundary, volumes by the divergence theorem, blade
// sections cut by a plane, and the solver's reader applied zone by zone.
#include "geometry/vec3.hpp"

#include <cstddef>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace flightsim::meshgen::testing {

struct ZoneProbe {
  std::size_t tets = 0, non_tets = 0;
  std::size_t non_positive = 0;            // tets of volume <= 1e-15 of the mean
  double tet_volume = 0.0;                 // sum of |V|
  std::size_t open_faces_without_group = 0;
  // Σ over the zone's boundary faces in each group of (1/6) a·(b×c), faces oriented out of
  // the zone: the volume each group encloses, negative for holes (blades).
  std::map<std::string, double> enclosed;
  std::map<std::string, std::size_t> boundary_faces;
};

[[nodiscard]] ZoneProbe probe_zone(const std::filesystem::path& file, const std::string& zone);

// Points where the triangles of a 2-D group cross the plane {p : n·p = offset}.
[[nodiscard]] std::vector<Vec3> plane_section(const std::filesystem::path& file, const std::string& group,
                                              const Vec3& n, double offset);

// solver::read_gmsh_file, then for each zone solver::build_mesh on that zone's cells with its
// own groups; interface groups renamed "farfield_<name>" (the reader has no interface kind
// yet). Returns the cells per zone; throws the reader's MeshError on any problem.
[[nodiscard]] std::map<std::string, std::size_t> read_zones_with_solver(const std::filesystem::path& file);

}  // namespace flightsim::meshgen::testing
