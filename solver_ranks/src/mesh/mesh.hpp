// SPDX-License-Identifier: MIT
#pragma once
// Face-based unstructured mesh in structure-of-arrays form (STYLE §3.4): faces ordered interior
// first, then boundary faces grouped by patch; every face normal is unit and points out of its
// owner; interior faces have owner < neighbour. Coordinates are in the zone's own frame.
// On a partition (mesh/partition.hpp) a rank's mesh holds its owned cells first, then its halo
// cells; its interior faces are those between two owned cells, then those between an owned and
// a halo cell, each keeping the global mesh's orientation (so there the owner may be a halo cell).
#include "mesh/cell_shapes.hpp"

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace flightsim::solver {

// 32-bit local indices (STYLE §3.4); global ids stay 64-bit (gmsh tags).
using CellIdx = std::uint32_t;
using FaceIdx = std::uint32_t;
using NodeIdx = std::uint32_t;
using ZoneIdx = std::uint16_t;

// interface: one side of a sliding interface between two zones (assembly/sliding_interface.hpp).
enum class BoundaryKind : unsigned char { wall, farfield, interface };

struct Patch {
  std::string name;  // the Gmsh physical group name
  BoundaryKind kind;
  FaceIdx begin, end;
};

struct NodeSoA {
  std::vector<double> x, y, z;
};

// Zone of each node: the one zone of the cells around it, or shared_zone_node where cells of
// several zones meet (a conformal zone: it cannot move apart from its neighbours).
inline constexpr ZoneIdx shared_zone_node = 0xffff;

struct CellSoA {
  std::vector<double> volume, cx, cy, cz;
  std::vector<std::size_t> gmsh_tag;  // for error messages and output
  std::vector<std::uint64_t> global_id;  // index in the global mesh (= local index when serial)
  std::vector<ZoneIdx> zone;             // index into Mesh::zones
  // Cell nodes (CSR) in Gmsh order, for output.
  std::vector<CellShape> shape;
  std::vector<std::uint32_t> node_offset;  // n_cells + 1
  std::vector<NodeIdx> nodes;
};

struct FaceSoA {
  std::vector<CellIdx> owner;      // all faces
  std::vector<CellIdx> neighbour;  // interior faces only
  std::vector<double> nx, ny, nz, area, cx, cy, cz;
  // Face nodes (CSR), ordered so that the right-hand rule gives the normal out of the owner.
  std::vector<std::uint32_t> node_offset;  // n_faces + 1
  std::vector<NodeIdx> nodes;
  FaceIdx n_interior = 0;
  FaceIdx n_inner = 0;  // interior faces [0, n_inner) join two owned cells (= n_interior when serial)
};

struct Mesh {
  NodeSoA nodes;
  CellSoA cells;
  FaceSoA faces;
  std::vector<Patch> patches;
  std::vector<std::string> zones{"fluid"};  // names (3-D physical groups), each zone with its own motion
  std::vector<ZoneIdx> node_zone;           // per node; see shared_zone_node
  CellIdx n_owned = 0;             // cells [0, n_owned) are owned, the rest are halo copies
  std::uint64_t fingerprint = 0;   // hash of the global mesh (checkpoints refuse other meshes)

  [[nodiscard]] CellIdx n_cells() const noexcept { return static_cast<CellIdx>(cells.volume.size()); }
  [[nodiscard]] FaceIdx n_faces() const noexcept { return static_cast<FaceIdx>(faces.owner.size()); }
  [[nodiscard]] NodeIdx n_nodes() const noexcept { return static_cast<NodeIdx>(nodes.x.size()); }
};

}  // namespace flightsim::solver
