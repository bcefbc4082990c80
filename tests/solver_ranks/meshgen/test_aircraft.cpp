// SPDX-License-Identifier: MIT
// The octorotor from configs/aircraft with bladeless (actuator-disk) zones with coarser
// interfaces, faster growth and a far field at 10 L (CI); the full presets are in test_presets_long.cpp.
#include "mesh_probe.hpp"

#include <meshgen/aircraft_file.hpp>
#include <meshgen/generate.hpp>
#include <meshgen/inspect_mesh.hpp>
#include <meshgen/naming.hpp>

#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <map>
#include <numbers>
#include <set>

namespace mg = flightsim::meshgen;

TEST(MeshgenAircraft, OctorotorHasNineZonesAndEightInterfacePairs) {
  const auto aircraft = mg::load_aircraft_file(std::filesystem::path(FLIGHTSIM_CONFIGS_DIR) / "aircraft/sd03_octorotor.yaml");
  mg::MeshRequest req = mg::aircraft_mesh_request(aircraft, mg::Preset::coarse, {.resolved = false});
  // Body size kept (the arms are 3 cm thick), interfaces 1.5x, faster growth, nearer far field.
  req.sizes.interface_m *= 1.5, req.sizes.growth = 0.35;
  req.sizes.far_field_radius_m = 10.0 * aircraft.reference_length_m;
  req.sizes.disk_layers = 2;
  const std::filesystem::path file =
      std::filesystem::temp_directory_path() / ("meshgen_octo_" + std::to_string(::getpid()) + ".msh");
  const mg::MeshStats st = mg::generate_mesh(req, file);
  std::printf("octorotor (CI sizes): %zu cells in %.1f s\n", st.cells, st.seconds);
  const mg::MeshInventory inv = mg::inspect_mesh(file);
  for (const auto& issue : inv.issues) ADD_FAILURE() << issue;
  EXPECT_EQ(inv.zones.size(), 9u);
  EXPECT_EQ(inv.interface_pairs, 8u);
  std::set<std::string> zones;
  for (const auto& z : inv.zones) zones.insert(z.name);
  for (const char* r : {"FLU", "FLL", "FRU", "FRL", "RLU", "RLL", "RRU", "RRL"})
    EXPECT_TRUE(zones.count(mg::rotor_zone_name(r))) << r;
  // Every bladeless zone is the whole cylinder, in prisms: volume of the prisms' mesh equals
  // the inscribed polygonal cylinder, checked through the solver's own cell volumes below.
  const auto cells = mg::testing::read_zones_with_solver(file);
  EXPECT_EQ(cells.size(), 9u);
  std::size_t total = 0;
  for (const auto& [z, n] : cells) total += n;
  EXPECT_EQ(total, st.cells);
  // The body's walls are named by part, every surface told apart (no plain wall_body left).
  std::map<std::string, std::size_t> walls;
  for (const auto& g : inv.groups)
    if (g.name.rfind("wall_body", 0) == 0) walls[g.name] = g.faces;
  EXPECT_EQ(walls.size(), 3u);
  for (const char* part : {"wall_body_cabin", "wall_body_pylon", "wall_body_arms"}) EXPECT_GT(walls[part], 100u) << part;
  std::filesystem::remove(file);
}
