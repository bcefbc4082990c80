// SPDX-License-Identifier: MIT
// The aircraft surface handed to the viewer: every wall face and nothing else, triangles wound
// out of the body, closed around a body.
#include "mesh/gmsh_reader.hpp"
#include "mesh/mesh_builder.hpp"
#include "mesh/wall_surface.hpp"
#include "geometry/vec3.hpp"
#include "support/test_meshes.hpp"

#include <gtest/gtest.h>

#include <map>
#include <numbers>
#include <utility>

namespace fs = flightsim::solver;
namespace ft = flightsim::solver::testing;

namespace {

flightsim::Vec3 vertex(const fs::WallSurface& s, std::uint32_t v) {
  return {s.vertices[3 * v], s.vertices[3 * v + 1], s.vertices[3 * v + 2]};
}

struct Totals {
  double area = 0.0, volume = 0.0;  // volume = 1/3 sum x . n A (divergence theorem), > 0 if wound outward
};

Totals totals(const fs::WallSurface& s) {
  Totals t;
  for (std::size_t k = 0; k < s.triangle_count(); ++k) {
    const flightsim::Vec3 a = vertex(s, s.triangles[3 * k]), b = vertex(s, s.triangles[3 * k + 1]), c = vertex(s, s.triangles[3 * k + 2]);
    const flightsim::Vec3 twice_area = flightsim::cross(b - a, c - a);
    t.area += 0.5 * flightsim::norm(twice_area);
    t.volume += flightsim::dot(a, twice_area) / 6.0;
  }
  return t;
}

double wall_face_area(const fs::Mesh& m) {
  double a = 0.0;
  for (const auto& p : m.patches)
    if (p.kind == fs::BoundaryKind::wall)
      for (fs::FaceIdx f = p.begin; f < p.end; ++f) a += m.faces.area[f];
  return a;
}

TEST(WallSurface, SphereIsClosedWoundOutwardAndHasTheWallsArea) {
  ft::TempMesh file("wall_surface_sphere");
  const double r = 0.5;
  ft::write_sphere_in_box(file.path(), 2.0, r, 0.1, 0.6);
  const fs::Mesh m = fs::build_mesh(fs::read_gmsh_file(file.path()));
  const fs::WallSurface s = fs::wall_surface(m);
  ASSERT_EQ(s.parts, std::vector<std::string>{"wall"});
  ASSERT_GT(s.triangle_count(), 100u);
  const Totals t = totals(s);
  EXPECT_NEAR(t.area, wall_face_area(m), 1e-12 * t.area);
  // Outward winding gives the enclosed volume with a plus sign; the polyhedron is inscribed.
  const double sphere = 4.0 / 3.0 * std::numbers::pi * r * r * r;
  EXPECT_GT(t.volume, 0.95 * sphere);
  EXPECT_LT(t.volume, sphere);
  // Closed and consistently oriented: every directed edge once, and its reverse once.
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> edges;
  for (std::size_t k = 0; k < s.triangle_count(); ++k)
    for (int e = 0; e < 3; ++e) ++edges[{s.triangles[3 * k + e], s.triangles[3 * k + (e + 1) % 3]}];
  for (const auto& [edge, count] : edges) {
    ASSERT_EQ(count, 1) << edge.first << "-" << edge.second;
    ASSERT_EQ(edges.count({edge.second, edge.first}), 1u) << edge.first << "-" << edge.second;
  }
  // Only the vertices of the sphere are kept (not the far field's).
  for (std::size_t v = 0; v < s.vertices.size() / 3; ++v) EXPECT_NEAR(flightsim::norm(vertex(s, static_cast<std::uint32_t>(v))), r, 1e-6);
}

TEST(WallSurface, QuadrilateralWallFacesBecomeTwoTrianglesEach) {
  ft::TempMesh file("wall_surface_mixed");
  ft::write_mixed_mesh(file.path());
  const fs::Mesh m = fs::build_mesh(fs::read_gmsh_file(file.path()));
  const fs::WallSurface s = fs::wall_surface(m);
  std::size_t expected = 0;
  for (const auto& p : m.patches)
    if (p.kind == fs::BoundaryKind::wall)
      for (fs::FaceIdx f = p.begin; f < p.end; ++f) expected += m.faces.node_offset[f + 1] - m.faces.node_offset[f] - 2;
  EXPECT_EQ(s.triangle_count(), expected);
  EXPECT_EQ(s.parts, std::vector<std::string>{"wall_box"});
  EXPECT_NEAR(totals(s).area, wall_face_area(m), 1e-13);
  EXPECT_NEAR(totals(s).area, 4.0 * 3.0, 1e-12);  // the four long sides of [0,3]x[0,1]x[0,1]
}

}  // namespace
