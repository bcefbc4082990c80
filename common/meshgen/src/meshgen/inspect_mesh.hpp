// SPDX-License-Identifier: MIT
#pragma once
// Reads any .msh (generated or a user's own) and checks it against the naming contract
// (naming.hpp): zones, their cells, each 2-D group's faces, area and zone, and every breach.
// A rotor zone is either sliding (both interface groups, no node shared with another zone) or
// conformal (no interface group, nodes shared with `body`). In both layouts every face of a
// 2-D group bounds exactly one cell (no group inside the mesh) and every boundary face of the
// mesh is in a group.
#include "meshgen/naming.hpp"

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

namespace flightsim::meshgen {

struct ZoneInfo {
  std::string name;
  std::size_t cells = 0;
  double volume_m3 = 0.0;   // sum of the linear tetrahedra's volumes (other shapes: not counted)
};

struct SurfaceGroupInfo {
  std::string name;
  GroupName meaning;
  std::string zone;         // the zone whose nodes carry every face ("" if none or several)
  std::size_t faces = 0;
  double area_m2 = 0.0;
};

struct MeshInventory {
  std::vector<ZoneInfo> zones;
  std::vector<SurfaceGroupInfo> groups;
  std::vector<std::string> issues;  // empty: the mesh follows the contract
  std::size_t interface_pairs = 0;   // sliding rotor zones (interface_<R>_inner/_outer)
  std::size_t conformal_zones = 0;   // rotor zones without interface groups, sharing nodes with body
};

// Opens its own Gmsh scope. Throws std::runtime_error if the file cannot be read.
[[nodiscard]] MeshInventory inspect_mesh(const std::filesystem::path& file);

}  // namespace flightsim::meshgen
