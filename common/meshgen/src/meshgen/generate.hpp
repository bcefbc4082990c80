// SPDX-License-Identifier: MIT
#pragma once
// Builds the CAD model of a MeshRequest, names it by the contract (naming.hpp), meshes it and
// writes .msh v4.1 (binary). No cache here (mesh_cache.hpp).
//
// Sliding layout (default): each zone is built and meshed in a Gmsh model of its own, then all
// are copied into one discrete model that is written. So the two sides of an interface never
// share nodes, and Gmsh's OpenCASCADE attribute lookup (by bounding box) cannot hand a rotor
// zone's extrusion layers to the body zone's coincident copy of its surface.
// Conformal layout (MeshRequest::conformal_zones, bladeless only): one model, tetrahedra
// everywhere, the zones share their faces and nodes (conformal_model.hpp).
#include "meshgen/mesh_request.hpp"

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

namespace flightsim::meshgen {

struct ZoneCells {
  std::string zone;  // body, rotor_<R>, tilt_<R>
  std::size_t cells = 0;
};

struct MeshStats {
  std::size_t cells = 0;          // 3-D elements, all zones
  std::size_t nodes = 0;
  std::vector<ZoneCells> zones;
  double seconds = 0.0;           // geometry + meshing + writing
};

struct GenerateOptions {
  bool verbose = false;           // Gmsh's own log on the terminal
  int optimize_passes = 1;        // Gmsh tetrahedron optimisation (Mesh.Optimize)
};

// Throws GeometryError (parameters, CAD, zones overlapping the body or each other) or
// std::runtime_error from Gmsh. Opens and closes its own Gmsh scope.
MeshStats generate_mesh(const MeshRequest& request, const std::filesystem::path& out, const GenerateOptions& opt = {});


// Number of generate_mesh calls that reached the mesher in this process (the cache test uses it).
[[nodiscard]] std::size_t meshing_runs() noexcept;

}  // namespace flightsim::meshgen
