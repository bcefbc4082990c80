// SPDX-License-Identifier: MIT
#include "pitch_rotor_mesh.hpp"

#include "mesh_naming/blade_axes.hpp"
#include "mesh_naming/naming.hpp"

#include <meshgen/generate.hpp>
#include <meshgen/mesh_request.hpp>

#include <numbers>

namespace flightsim::solver::testing {

namespace {
constexpr double deg = std::numbers::pi / 180.0;
}

scenario::RotorSpec pitch_rotor() {
  return {.name = "T", .hub_m = {0.3, 0.2, -0.1}, .axis = {0, 1, 0}, .spin = -1, .radius_m = 0.8, .blades = 3,
          .root_chord_m = 0.1, .tip_chord_m = 0.05, .root_cutout = 0.15, .twist_rad = -10 * deg,
          .collective_rad = 10.3 * deg, .airfoil = "naca0012", .hover_rpm = 1930};
}

void write_pitch_rotor_mesh(const std::filesystem::path& file) {
  namespace mg = flightsim::meshgen;
  mg::MeshRequest r = mg::single_rotor_mesh_request(pitch_rotor(), mg::Preset::coarse, {.resolved = true, .pitch_zones = true});
  r.sizes.blade_m = 0.025, r.sizes.interface_m = 0.14, r.sizes.far_m = 0.8, r.sizes.growth = 0.4;
  r.sizes.far_field_radius_m = 3.0;
  (void)mg::generate_mesh(r, file);
}

std::vector<RotorTurn> pitch_rotor_turns() {
  const scenario::RotorSpec s = pitch_rotor();
  RotorTurn t{s.name, s.hub_m, s.axis, s.spin, 0.0};
  t.pitch = BladePitch{s.blades, s.collective_rad};
  return {t};
}

std::vector<InterfaceAxis> pitch_rotor_axes() {
  const scenario::RotorSpec s = pitch_rotor();
  std::vector<InterfaceAxis> axes{{s.name, s.hub_m, s.axis}};
  for (int k = 0; k < s.blades; ++k)
    axes.push_back({mesh_naming::pitch_zone_name(s.name, k), s.hub_m, mesh_naming::blade_pitch_axis(s.axis, k, s.blades)});
  return axes;
}

}  // namespace flightsim::solver::testing
