// SPDX-License-Identifier: MIT
#include "two_zone_mesh.hpp"

#include "mesh/gmsh_reader.hpp"
#include "motion/turning_zones.hpp"

#include <unistd.h>

#include <meshgen/generate.hpp>
#include <meshgen/mesh_request.hpp>

#include <string>

namespace flightsim::solver::testing {

namespace {

struct Rotor {
  const char* name;
  Vec3 hub, axis;
};
const Rotor rotors[] = {{"A", {-1.3, 0.0, 0.0}, {0.0, 1.0, 0.0}},
                        {"B", {1.3, 0.2, 0.0}, {0.5, 0.8660254037844386, 0.0}}};  // tilted 30 degrees

}  // namespace

namespace {

void write_mesh(const std::filesystem::path& file, bool conformal, double size) {
  namespace mg = flightsim::meshgen;
  mg::MeshRequest req;
  req.conformal_zones = conformal;
  req.name = "sliding_test";
  req.body = mg::BodyShape::none;
  req.reference_length_m = 1.0;
  req.size_m = {1.0, 1.0, 1.0};
  for (const Rotor& r : rotors) {
    scenario::RotorSpec spec;
    spec.name = r.name, spec.hub_m = {r.hub.x, r.hub.y, r.hub.z}, spec.axis = {r.axis.x, r.axis.y, r.axis.z};
    spec.radius_m = 0.9, spec.blades = 3, spec.root_chord_m = 0.1, spec.tip_chord_m = 0.1, spec.root_cutout = 0.2;
    req.rotors.push_back(mg::rotor_zone_spec(spec, {.resolved = false}));
  }
  req.sizes = {.body_m = 0.0, .blade_m = 0.0, .interface_m = 0.16 * size, .far_m = 1.2, .growth = 0.4 * size,
               .disk_layers = 2, .far_field_radius_m = 4.0};
  (void)mg::generate_mesh(req, file);
}

}  // namespace

void write_two_zone_mesh(const std::filesystem::path& file) { write_mesh(file, false, 1.0); }
void write_two_zone_mesh(const std::filesystem::path& file, double size) { write_mesh(file, false, size); }
void write_two_zone_conformal_mesh(const std::filesystem::path& file, double size) { write_mesh(file, true, size); }

const RawMesh& two_zone_raw_mesh() {
  static const RawMesh raw = [] {
    const auto file = std::filesystem::temp_directory_path() / ("two_zones_" + std::to_string(::getpid()) + ".msh");
    write_two_zone_mesh(file);
    RawMesh r = read_gmsh_file(file);
    std::filesystem::remove(file);
    return r;
  }();
  return raw;
}

std::vector<InterfaceAxis> two_zone_axes() {
  std::vector<InterfaceAxis> a;
  for (const Rotor& r : rotors) a.push_back({r.name, r.hub, r.axis});
  return a;
}

std::vector<RigidPose> two_zone_poses(const Mesh& mesh, double t, double omega) {
  std::vector<RotorTurn> turns;
  for (const Rotor& r : rotors) turns.push_back({r.name, r.hub, r.axis, 1, omega * 60.0 / (2.0 * 3.14159265358979323846)});
  return zone_poses_at(mesh.zones.size(), turning_zones(mesh, turns, 1.0), t);
}

}  // namespace flightsim::solver::testing
