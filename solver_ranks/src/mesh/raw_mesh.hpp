// SPDX-License-Identifier: MIT
#pragma once
// Cells and boundary elements as read from a file, before faces are built.
#include "mesh/cell_shapes.hpp"
#include "mesh/mesh.hpp"

#include <array>
#include <stdexcept>
#include <string>
#include <vector>

namespace flightsim::solver {

struct RawCell {
  CellShape shape;
  std::size_t tag;                // Gmsh element tag
  std::array<NodeIdx, 8> nodes;   // first n_cell_nodes(shape) used
  ZoneIdx zone = 0;               // index into RawMesh::zones
};

struct RawFace {
  std::uint8_t n_nodes;
  std::array<NodeIdx, 4> nodes;
};

struct RawBoundaryGroup {
  std::string name;
  std::vector<RawFace> faces;
};

struct RawMesh {
  NodeSoA nodes;
  std::vector<RawCell> cells;
  std::vector<RawBoundaryGroup> groups;
  std::vector<std::string> zones{"fluid"};  // 3-D physical groups; one unnamed zone without them
};

// Thrown for invalid meshes; what() lists every problem found (element/face and coordinates).
class MeshError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace flightsim::solver
