// SPDX-License-Identifier: MIT
// The launcher's meshing step: a scenario with solver.model euler and solver.euler.mesh_preset
// (no mesh_file) gets the aircraft's mesh from meshgen's cache (generated on a miss) before any
// process starts; the run's resolved scenario then names that file in mesh_file.
#pragma once

#include <cstddef>
#include <filesystem>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>

#include "scenario/scenario.hpp"

namespace flightsim::launcher {

// Bad input or a failed meshing run; the message names the scenario key or the aircraft file.
class MeshPreparationError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct PreparedMesh {
  std::filesystem::path file;
  std::size_t cells = 0;
  double seconds = 0.0;      // meshing time (as recorded when the mesh was made, on a hit)
  bool from_cache = false;
};

struct PrepareMeshOptions {
  std::filesystem::path cache_dir;                 // empty: meshgen's default ($FLIGHTSIM_MESH_CACHE, ...)
  std::function<void(const std::string&)> say = {};  // progress lines; may be empty
  // Meshing runs in a child process killed after this long: Gmsh 4.8 can hang (a multicopter
  // with a single arm never leaves its surface mesher), and a hang must not hold the run.
  double time_limit_s = 1200.0;
  std::function<bool()> interrupted = {};  // polled while meshing (Ctrl-C): true kills the child
};

// Nothing to do (nullopt) unless the model is euler. Euler with mesh_file: that file, untouched
// (nullopt), once it is known to be a .msh that follows the naming contract. Euler with mesh_preset: bladeless zones in the conformal layout when rotor_model is
// actuator_disk, resolved blades (sliding zones) otherwise; then s.solver.euler.mesh_file names
// the mesh and mesh_preset is cleared (the two exclude each other in a scenario). Euler with
// neither, or meshing failing: MeshPreparationError.
std::optional<PreparedMesh> prepare_mesh(scenario::Scenario& s, const PrepareMeshOptions& options = {});

}  // namespace flightsim::launcher
