// SPDX-License-Identifier: MIT
// The conformal layout for actuator disks: one mesh whose rotor zone shares its faces and
// nodes with the body zone, no surface group inside, loadable by the solver's reader as it is.
#include <meshgen/geometry_error.hpp>
#include <meshgen/gmsh_scope.hpp>
#include <meshgen/inspect_mesh.hpp>
#include <meshgen/mesh_cache.hpp>

#include <mesh/gmsh_reader.hpp>

#include <gmsh.h>
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <set>

namespace mg = flightsim::meshgen;

namespace {

flightsim::scenario::RotorSpec small_rotor() {
  return {.name = "C", .hub_m = {0, 0, 0}, .axis = {0, 1, 0}, .spin = 1, .radius_m = 1.0, .blades = 2,
          .root_chord_m = 0.1, .tip_chord_m = 0.1, .root_cutout = 0.2, .twist_rad = 0.0, .collective_rad = 0.1,
          .airfoil = "naca0012", .hover_rpm = 1000};
}

// Small sizes so the test takes well under a second; 8+ cells across the radius in the disk.
mg::MeshRequest small_conformal_request() {
  mg::MeshRequest req = mg::conformal(mg::single_rotor_mesh_request(small_rotor(), mg::Preset::coarse, {.resolved = false}));
  req.sizes.interface_m = 0.12, req.sizes.far_m = 2.0, req.sizes.growth = 0.4, req.sizes.far_field_radius_m = 6.0;
  return req;
}

std::filesystem::path temp_dir(const std::string& what) {
  return std::filesystem::temp_directory_path() / ("meshgen_" + what + "_" + std::to_string(::getpid()));
}

std::set<std::size_t> zone_nodes(const std::string& zone) {
  gmsh::vectorpair groups;
  gmsh::model::getPhysicalGroups(groups, 3);
  std::set<std::size_t> nodes;
  for (const auto& [dim, tag] : groups) {
    std::string name;
    gmsh::model::getPhysicalName(dim, tag, name);
    if (name != zone) continue;
    std::vector<int> ents;
    gmsh::model::getEntitiesForPhysicalGroup(dim, tag, ents);
    for (const int e : ents) {
      std::vector<int> types;
      std::vector<std::vector<std::size_t>> etags, enodes;
      gmsh::model::mesh::getElements(types, etags, enodes, 3, e);
      for (const auto& n : enodes) nodes.insert(n.begin(), n.end());
    }
  }
  return nodes;
}

}  // namespace

TEST(MeshgenConformal, SingleRotorZoneSharesTheCylinderNodesWithTheBodyZone) {
  const std::filesystem::path dir = temp_dir("conformal");
  std::filesystem::remove_all(dir);
  const mg::MeshRequest req = small_conformal_request();
  const mg::MeshResult res = mg::cached_mesh(req, {.dir = dir});
  ASSERT_EQ(res.stats.zones.size(), 2u);
  EXPECT_EQ(res.stats.zones[0].zone, "body");
  EXPECT_EQ(res.stats.zones[1].zone, "rotor_C");
  EXPECT_GT(res.stats.zones[1].cells, 500u);

  // Contract check: one conformal zone, no interface pair, only the far field as a group.
  const mg::MeshInventory inv = mg::inspect_mesh(res.file);
  for (const auto& issue : inv.issues) ADD_FAILURE() << issue;
  EXPECT_EQ(inv.conformal_zones, 1u);
  EXPECT_EQ(inv.interface_pairs, 0u);
  ASSERT_EQ(inv.groups.size(), 1u);
  EXPECT_EQ(inv.groups[0].name, "farfield");
  // The sphere of radius 6 m at h = 2 m: the facets lose about 2 % of its area.
  EXPECT_NEAR(inv.groups[0].area_m2, 4.0 * M_PI * 36.0, 0.04 * 4.0 * M_PI * 36.0);

  // Shared nodes, straight from the file: many, and each on the zone's cylinder surface.
  const mg::RotorZoneSpec& z = req.rotors[0];
  std::size_t shared = 0, off_surface = 0;
  {
    mg::GmshScope scope;
    gmsh::open(res.file.string());
    const auto body = zone_nodes("body"), rotor = zone_nodes("rotor_C");
    for (const std::size_t n : rotor) {
      if (!body.count(n)) continue;
      ++shared;
      std::vector<double> xyz, param;
      gmsh::model::mesh::getNode(n, xyz, param);
      const double ax = xyz[1] - z.hub_m[1], rad = std::hypot(xyz[0] - z.hub_m[0], xyz[2] - z.hub_m[2]);
      const bool side = std::abs(rad - z.zone_radius_m) < 1e-6;
      const bool cap = std::abs(std::abs(ax) - z.zone_half_height_m) < 1e-6 && rad < z.zone_radius_m + 1e-6;
      if (!side && !cap) ++off_surface;
    }
  }
  // Two caps of radius 1.1 m at h = 0.12 m hold a few hundred nodes each.
  EXPECT_GT(shared, 300u);
  EXPECT_EQ(off_surface, 0u);

  // The solver's reader and builder take the whole file as one conformal mesh.
  const flightsim::solver::Mesh mesh = flightsim::solver::load_gmsh_mesh(res.file);
  EXPECT_EQ(static_cast<std::size_t>(mesh.n_cells()), res.stats.cells);
  std::filesystem::remove_all(dir);
}

TEST(MeshgenConformal, LayoutIsPartOfTheCacheKeyAndNeedsBladelessZones) {
  const mg::MeshRequest sliding = mg::single_rotor_mesh_request(small_rotor(), mg::Preset::coarse, {.resolved = false});
  const mg::MeshRequest conf = mg::conformal(sliding);
  EXPECT_NE(mg::cache_key_text(conf), mg::cache_key_text(sliding));
  EXPECT_NE(mg::request_key_text(conf).find("layout=conformal"), std::string::npos);
  const mg::MeshRequest resolved = mg::single_rotor_mesh_request(small_rotor(), mg::Preset::coarse, {.resolved = true});
  EXPECT_THROW((void)mg::conformal(resolved), mg::GeometryError);
  // A tilting disk keeps no nacelle zone: the solver tilts it on the body's grid.
  flightsim::scenario::RotorSpec tilting = small_rotor();
  tilting.tilt = flightsim::scenario::NacelleTilt{.pivot_m = {0.0, -0.1, 0.0}};
  const mg::MeshRequest with_tilt = mg::single_rotor_mesh_request(tilting, mg::Preset::coarse, {.resolved = false});
  ASSERT_TRUE(with_tilt.rotors.front().tilt.has_value());
  const mg::MeshRequest conf_tilt = mg::conformal(with_tilt);
  EXPECT_FALSE(conf_tilt.rotors.front().tilt.has_value());
  EXPECT_EQ(mg::cache_key_text(conf_tilt), mg::cache_key_text(conf));
}

// Two boxes sharing a face, meshed as one: grouping the shared face is a breach that
// inspect_mesh names; without it the two zones form a valid conformal mesh.
TEST(MeshgenConformal, InspectRejectsASurfaceGroupInsideTheMesh) {
  const std::filesystem::path dir = temp_dir("inside");
  std::filesystem::create_directories(dir);
  for (const bool group_inside : {false, true}) {
    const std::filesystem::path file = dir / (group_inside ? "bad.msh" : "good.msh");
    {
      mg::GmshScope scope;
      namespace occ = gmsh::model::occ;
      gmsh::model::add("boxes");
      const int a = occ::addBox(0, 0, 0, 1, 1, 1), b = occ::addBox(0.25, 0.25, 0.25, 0.5, 0.5, 0.5);
      gmsh::vectorpair out;
      std::vector<gmsh::vectorpair> map;
      occ::fragment({{3, a}}, {{3, b}}, out, map);
      occ::synchronize();
      const int inner = map[1][0].second;
      int outer = -1;
      for (const auto& [dim, tag] : out)
        if (dim == 3 && tag != inner) outer = tag;
      gmsh::model::setPhysicalName(3, gmsh::model::addPhysicalGroup(3, {outer}), "body");
      gmsh::model::setPhysicalName(3, gmsh::model::addPhysicalGroup(3, {inner}), "rotor_X");
      gmsh::vectorpair inner_faces, outer_faces;
      gmsh::model::getBoundary({{3, inner}}, inner_faces, false, false, false);
      gmsh::model::getBoundary({{3, outer}}, outer_faces, false, false, false);
      std::set<int> in;
      for (const auto& [d, t] : inner_faces) in.insert(std::abs(t));
      std::vector<int> far;
      for (const auto& [d, t] : outer_faces)
        if (!in.count(std::abs(t))) far.push_back(std::abs(t));
      gmsh::model::setPhysicalName(2, gmsh::model::addPhysicalGroup(2, far), "farfield");
      if (group_inside)
        gmsh::model::setPhysicalName(2, gmsh::model::addPhysicalGroup(2, {*in.begin()}), "wall_body");
      gmsh::option::setNumber("Mesh.MeshSizeMax", 0.2);
      gmsh::model::mesh::generate(3);
      gmsh::write(file.string());
    }
    const mg::MeshInventory inv = mg::inspect_mesh(file);
    EXPECT_EQ(inv.conformal_zones, 1u);
    if (!group_inside) {
      EXPECT_TRUE(inv.issues.empty()) << inv.issues.front();
    } else {
      bool named = false;
      for (const auto& issue : inv.issues) named |= issue.find("'wall_body'") != std::string::npos &&
                                                    issue.find("inside the mesh") != std::string::npos;
      EXPECT_TRUE(named) << (inv.issues.empty() ? std::string("no issue") : inv.issues.front());
    }
  }
  std::filesystem::remove_all(dir);
}
