// SPDX-License-Identifier: MIT
// The octorotor's coarse preset, as the launcher meshes it for the demo: its thin arms must
// be resolved round. Faceted as triangular prisms (0.1 m facets on 4 cm rods) they drove the
// cells beside them to Mach 6 in the demo's flow. And the tiltrotor's walls, named by part.
#include "mesh_probe.hpp"

#include <meshgen/aircraft_file.hpp>
#include <meshgen/generate.hpp>
#include <meshgen/inspect_mesh.hpp>

#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <numbers>

namespace mg = flightsim::meshgen;

TEST(MeshgenBodySurface, OctorotorCoarseArmsAreRoundNotPrisms) {
  const auto aircraft = mg::load_aircraft_file(std::filesystem::path(FLIGHTSIM_CONFIGS_DIR) / "aircraft/sd03_octorotor.yaml");
  const mg::MeshRequest req = mg::conformal(mg::aircraft_mesh_request(aircraft, mg::Preset::coarse, {.resolved = false}));
  const std::filesystem::path file =
      std::filesystem::temp_directory_path() / ("meshgen_arms_" + std::to_string(::getpid()) + ".msh");
  const mg::MeshStats st = mg::generate_mesh(req, file);
  std::printf("octorotor coarse: %zu cells in %.1f s\n", st.cells, st.seconds);

  // The front-left arm runs from the pylon to the FLU/FLL axis midway between their zones.
  const mg::RotorZoneSpec* lo = nullptr;
  const mg::RotorZoneSpec* hi = nullptr;
  for (const auto& z : req.rotors) {
    if (z.name == "FLL") lo = &z;
    if (z.name == "FLU") hi = &z;
  }
  ASSERT_TRUE(lo && hi);
  const double y_arm = 0.5 * (lo->hub_m[1] + lo->zone_half_height_m + hi->hub_m[1] - hi->zone_half_height_m);
  const flightsim::Vec3 root{0.0, y_arm, 0.0}, tip{hi->hub_m[0], y_arm, hi->hub_m[2]};
  const flightsim::Vec3 along = flightsim::normalized(tip - root), middle = 0.5 * tip + 0.5 * root;

  // A plane across the arm halfway out cuts its wall in a ring. Every crossing lies on a
  // chord between two surface nodes, so its distance from the arm's axis is at least
  // r cos(pi / n) for n facets round: a prism (n = 3) gives 0.5, 8 facets 0.92.
  double r_min = 1e300, r_max = 0.0;
  std::size_t crossings = 0;
  for (const flightsim::Vec3& p : mg::testing::plane_section(file, "wall_body_arms", along, flightsim::dot(along, middle))) {
    const flightsim::Vec3 d = p - middle;
    const double r = flightsim::norm(d - flightsim::dot(d, along) * along);
    if (r > 0.2) continue;  // the cabin, further along the plane
    r_min = std::min(r_min, r), r_max = std::max(r_max, r), ++crossings;
  }
  std::filesystem::remove(file);
  ASSERT_GT(crossings, 0u) << "the plane did not cut the arm";
  std::printf("front-left arm section: %zu crossings, radius %.4f .. %.4f m\n", crossings, r_min, r_max);
  EXPECT_GT(r_min / r_max, std::cos(std::numbers::pi / 8.0)) << "arm faceted with fewer than 8 facets round";
}

// The V-22-like body's walls by part: a plane across the wing halfway to the starboard
// nacelle cuts wall_body_wing only inside the wing's section box (chord 0.13 L ahead of the
// hub line by 40 %, 21 % thick), and wall_body_fuselage never there.
TEST(MeshgenBodySurface, TiltrotorWallsAreNamedByPart) {
  const auto aircraft = mg::load_aircraft_file(std::filesystem::path(FLIGHTSIM_CONFIGS_DIR) / "aircraft/v22_tiltrotor.yaml");
  mg::MeshRequest req = mg::aircraft_mesh_request(aircraft, mg::Preset::coarse, {.resolved = false});
  req.sizes.interface_m *= 1.5, req.sizes.growth = 0.35;
  req.sizes.far_field_radius_m = 10.0 * aircraft.reference_length_m;
  req.sizes.disk_layers = 2;
  const std::filesystem::path file =
      std::filesystem::temp_directory_path() / ("meshgen_tilt_" + std::to_string(::getpid()) + ".msh");
  const mg::MeshStats st = mg::generate_mesh(req, file);
  std::printf("tiltrotor (CI sizes): %zu cells in %.1f s\n", st.cells, st.seconds);
  const mg::MeshInventory inv = mg::inspect_mesh(file);
  for (const auto& issue : inv.issues) ADD_FAILURE() << issue;
  std::map<std::string, std::size_t> walls;
  for (const auto& g : inv.groups)
    if (g.name.rfind("wall_body", 0) == 0) walls[g.name] = g.faces;
  EXPECT_EQ(walls.size(), 5u);
  for (const char* part : {"wall_body_fuselage", "wall_body_wing", "wall_body_nacelle_left", "wall_body_nacelle_right",
                           "wall_body_tail"})
    EXPECT_GT(walls[part], 50u) << part;

  const double L = aircraft.reference_length_m, chord = 0.13 * L, hub_x = 0.0, hub_z = 7.09;
  const flightsim::Vec3 span{0.0, 0.0, 1.0};
  const auto wing = mg::testing::plane_section(file, "wall_body_wing", span, 0.5 * hub_z);
  ASSERT_GT(wing.size(), 20u);
  double y_lo = 1e300, y_hi = -1e300;
  for (const flightsim::Vec3& p : wing) {
    EXPECT_GT(p.x, hub_x + 0.4 * chord - chord - 1e-3 * L);
    EXPECT_LT(p.x, hub_x + 0.4 * chord + 1e-3 * L);
    y_lo = std::min(y_lo, p.y), y_hi = std::max(y_hi, p.y);
  }
  EXPECT_NEAR(y_hi - y_lo, 0.21 * chord, 0.02 * chord);  // the NACA 0021 section's thickness
  EXPECT_TRUE(mg::testing::plane_section(file, "wall_body_fuselage", span, 0.5 * hub_z).empty());
  std::filesystem::remove(file);
}
