// SPDX-License-Identifier: MIT
#pragma once
// Meshes cached as .msh under a directory, keyed by a 64-bit FNV-1a hash of every parameter
// (request_key_text), the Gmsh version and the generator's own version. Each mesh has a
// sidecar <file>.key holding the full key text (checked on a hit, so a hash collision
// remeshes) and the mesh's statistics; files appear atomically (written, then renamed).
#include "meshgen/generate.hpp"

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

namespace flightsim::meshgen {

// Bumped whenever the geometry or meshing code changes what a request produces.
inline constexpr int generator_version = 5;  // 2: conformal layout, layout= in the key; 3: wall size from curvature; 4: blade_min_m grows the volume from the surface; 5: body walls named by part

struct CacheOptions {
  std::filesystem::path dir;   // empty: default_cache_dir()
};

struct MeshResult {
  std::filesystem::path file;
  MeshStats stats;             // on a hit: as recorded when the mesh was made
  bool from_cache = false;
  std::string hash;            // 16 hex digits
};

// $FLIGHTSIM_MESH_CACHE, else $XDG_CACHE_HOME/flightsim/meshes, else ~/.cache/flightsim/meshes.
[[nodiscard]] std::filesystem::path default_cache_dir();

[[nodiscard]] std::uint64_t fnv1a64(std::string_view text) noexcept;

// request_key_text plus the Gmsh version (asked from the library) and generator_version.
[[nodiscard]] std::string cache_key_text(const MeshRequest& r);

// The cached mesh for `r`, generated (and stored) first if absent.
[[nodiscard]] MeshResult cached_mesh(const MeshRequest& r, const CacheOptions& cache = {},
                                     const GenerateOptions& opt = {});

}  // namespace flightsim::meshgen
