// SPDX-License-Identifier: MIT
#pragma once
#include "mesh/mesh.hpp"
#include "mesh/raw_mesh.hpp"

namespace flightsim::solver {

struct MeshBuildOptions {
  bool renumber_cells = true;  // reverse Cuthill-McKee, for locality of the face loops
};

// Builds faces, patches and geometry, and checks the mesh: inverted or degenerate cells, faces
// shared by more than two cells, open cells, boundary faces in no physical group, groups with
// an unknown boundary kind. Throws MeshError naming every offending element and its position.
[[nodiscard]] Mesh build_mesh(const RawMesh& raw, const MeshBuildOptions& opt = {});

// Hash of a global mesh's sizes, cell volumes and face owners (stored in Mesh::fingerprint).
[[nodiscard]] std::uint64_t mesh_fingerprint(const Mesh& mesh);

// Boundary kind from a physical group name: "wall*" or "farfield*"; false if neither.
bool boundary_kind_from_name(const std::string& name, BoundaryKind& kind);

// Mesh::node_zone from the cells' zones and nodes.
[[nodiscard]] std::vector<ZoneIdx> node_zones(const Mesh& mesh);

}  // namespace flightsim::solver
