// SPDX-License-Identifier: MIT
#include "mesh/gmsh_reader.hpp"
#include "mesh/mesh_builder.hpp"
#include "mesh/rcm.hpp"
#include "geometry/vec3.hpp"
#include "support/test_meshes.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numeric>

namespace fs = flightsim::solver;
namespace ft = flightsim::solver::testing;

namespace {

// max over cells of |sum_f S_f| (outward); and total volume.
double max_closure_error(const fs::Mesh& m) {
  std::vector<flightsim::Vec3> s(m.n_cells());
  for (fs::FaceIdx f = 0; f < m.n_faces(); ++f) {
    const flightsim::Vec3 a = m.faces.area[f] * flightsim::Vec3{m.faces.nx[f], m.faces.ny[f], m.faces.nz[f]};
    s[m.faces.owner[f]] += a;
    if (f < m.faces.n_interior) s[m.faces.neighbour[f]] -= a;
  }
  double e = 0.0;
  for (const auto& v : s) e = std::max(e, flightsim::norm(v));
  return e;
}

double total_volume(const fs::Mesh& m) {
  return std::accumulate(m.cells.volume.begin(), m.cells.volume.end(), 0.0);
}

void expect_face_invariants(const fs::Mesh& m) {
  for (fs::FaceIdx f = 0; f < m.faces.n_interior; ++f) ASSERT_LT(m.faces.owner[f], m.faces.neighbour[f]);
  // Normals point out of the owner: from the owner's centroid toward the face centroid.
  for (fs::FaceIdx f = 0; f < m.n_faces(); ++f) {
    const auto o = m.faces.owner[f];
    const flightsim::Vec3 d{m.faces.cx[f] - m.cells.cx[o], m.faces.cy[f] - m.cells.cy[o], m.faces.cz[f] - m.cells.cz[o]};
    ASSERT_GT(flightsim::dot(d, {m.faces.nx[f], m.faces.ny[f], m.faces.nz[f]}), 0.0) << "face " << f;
  }
  // Patches tile the boundary faces contiguously after the interior faces.
  fs::FaceIdx next = m.faces.n_interior;
  for (const auto& p : m.patches) {
    EXPECT_EQ(p.begin, next);
    next = p.end;
  }
  EXPECT_EQ(next, m.n_faces());
}

}  // namespace

TEST(MeshBuild, TetraBoxCellsAreClosedAndTheVolumeIsExact) {
  ft::TempMesh file("box_tets");
  ft::write_box_tetra_mesh(file.path(), 1.0, 2.0, 3.0, 0.3, "farfield");
  const fs::Mesh m = fs::load_gmsh_mesh(file.path());
  EXPECT_GT(m.n_cells(), 1000u);
  EXPECT_LT(max_closure_error(m), 1e-14);
  EXPECT_NEAR(total_volume(m), 6.0, 6.0 * 1e-13);
  ASSERT_EQ(m.patches.size(), 1u);
  EXPECT_EQ(m.patches[0].kind, fs::BoundaryKind::farfield);
  // Boundary area vectors of a closed domain sum to zero; total boundary area = box surface.
  double area = 0.0;
  for (fs::FaceIdx f = m.patches[0].begin; f < m.patches[0].end; ++f) area += m.faces.area[f];
  EXPECT_NEAR(area, 2.0 * (2.0 + 3.0 + 6.0), 1e-12);
  expect_face_invariants(m);
}

TEST(MeshBuild, MixedPyramidHexaPrismMeshIsClosedWithExactVolume) {
  ft::TempMesh file("mixed");
  ft::write_mixed_mesh(file.path());
  const fs::Mesh m = fs::load_gmsh_mesh(file.path());
  EXPECT_EQ(m.n_cells(), 9u);
  EXPECT_LT(max_closure_error(m), 1e-14);
  EXPECT_NEAR(total_volume(m), 3.0, 1e-14);
  for (const double v : m.cells.volume) EXPECT_GT(v, 0.0);
  // 6 pyramids: 12 interior tri faces + 1 quad to the hexa; hexa-prism 1; prism-prism 1.
  EXPECT_EQ(m.faces.n_interior, 15u);
  ASSERT_EQ(m.patches.size(), 2u);
  EXPECT_EQ(m.patches[0].name, "wall_box");
  EXPECT_EQ(m.patches[1].kind, fs::BoundaryKind::farfield);
  EXPECT_EQ(m.patches[1].end - m.patches[1].begin, 2u);  // the x = 0 and x = 3 quads
  expect_face_invariants(m);
}

TEST(MeshBuild, ReverseCuthillMcKeeReducesTheBandwidth) {
  ft::TempMesh file("box_rcm");
  ft::write_box_tetra_mesh(file.path(), 4.0, 0.5, 0.5, 0.15, "wall");
  const fs::RawMesh raw = fs::read_gmsh_file(file.path());
  const fs::Mesh plain = fs::build_mesh(raw, {.renumber_cells = false});
  const fs::Mesh rcm = fs::build_mesh(raw);
  auto face_bandwidth = [](const fs::Mesh& m) {
    std::uint32_t b = 0;
    for (fs::FaceIdx f = 0; f < m.faces.n_interior; ++f) b = std::max(b, m.faces.neighbour[f] - m.faces.owner[f]);
    return b;
  };
  EXPECT_LT(face_bandwidth(rcm), face_bandwidth(plain) / 2);
  EXPECT_NEAR(total_volume(rcm), 1.0, 1e-13);
}

TEST(MeshChecks, InvertedCellIsReportedWithItsElementAndPosition) {
  fs::RawMesh raw;
  raw.nodes = {{0, 1, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 1}};
  raw.cells.push_back({fs::CellShape::tetra, 42, {0, 2, 1, 3}});  // two nodes swapped
  try {
    (void)fs::build_mesh(raw);
    FAIL() << "expected MeshError";
  } catch (const fs::MeshError& e) {
    const std::string w = e.what();
    EXPECT_NE(w.find("inverted tetrahedron element 42"), std::string::npos) << w;
    EXPECT_NE(w.find("(0.25, 0.25, 0.25)"), std::string::npos) << w;
  }
}

TEST(MeshChecks, DegenerateCellIsReported) {
  fs::RawMesh raw;
  raw.nodes = {{0, 1, 0, 0.5}, {0, 0, 1, 0.5}, {0, 0, 0, 0}};  // flat
  raw.cells.push_back({fs::CellShape::tetra, 7, {0, 1, 2, 3}});
  EXPECT_THROW(
      {
        try {
          (void)fs::build_mesh(raw);
        } catch (const fs::MeshError& e) {
          EXPECT_NE(std::string(e.what()).find("degenerate tetrahedron element 7"), std::string::npos) << e.what();
          throw;
        }
      },
      fs::MeshError);
}

TEST(MeshChecks, UnnamedBoundaryFaceAndUnknownGroupKindAreReportedTogether) {
  fs::RawMesh raw;
  raw.nodes = {{0, 1, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 1}};
  raw.cells.push_back({fs::CellShape::tetra, 3, {0, 1, 2, 3}});
  raw.groups.push_back({"wall", {{3, {0, 1, 2, 0}}, {3, {0, 1, 3, 0}}}});
  raw.groups.push_back({"inlet", {{3, {0, 2, 3, 0}}}});  // face 1-2-3 is in no group
  try {
    (void)fs::build_mesh(raw);
    FAIL() << "expected MeshError";
  } catch (const fs::MeshError& e) {
    const std::string w = e.what();
    EXPECT_NE(w.find("\"inlet\" has an unknown kind (names must start with one of: wall, farfield, interface)"), std::string::npos) << w;
    EXPECT_NE(w.find("unnamed boundary face of tetrahedron element 3 at (0.333333, 0.333333, 0.333333)"),
              std::string::npos)
        << w;
  }
}

TEST(MeshChecks, MissingFileIsAClearError) {
  EXPECT_THROW((void)fs::read_gmsh_file("/nonexistent/mesh.msh"), fs::MeshError);
}
