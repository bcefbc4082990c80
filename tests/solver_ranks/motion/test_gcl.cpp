// SPDX-License-Identifier: MIT
// Geometric conservation law: swept volumes close for every cell, and a uniform flow stays
// uniform to round-off on a grid in arbitrary rigid motion.
#include "mesh/gmsh_reader.hpp"
#include "mesh/polygon_geometry.hpp"
#include "motion/grid_geometry.hpp"
#include "support/test_meshes.hpp"
#include "time/flow_solver.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace fs = flightsim::solver;
namespace ft = flightsim::solver::testing;

namespace {

// Translation with acceleration, and a tumbling attitude: a precessing, nutating composition of
// three rotations with non-constant rates.
fs::RigidPose tumbling_pose(double t) {
  const flightsim::Vec3 c{0.4 * t + 0.3 * t * t, -0.2 * t, 0.1 * std::sin(2.0 * t)};
  const fs::Quaternion q = fs::axis_angle({0, 1, 0}, 0.5 * t + 0.2 * t * t) *
                           fs::axis_angle({1, 0.3, 0}, 0.8 * std::sin(t)) * fs::axis_angle({0, 0, 1}, 1.1 * t);
  return {c, q};
}

const fs::Mesh& box_mesh() {
  static const fs::Mesh mesh = [] {
    ft::TempMesh file("gcl_box");
    ft::write_box_tetra_mesh(file.path(), 1.0, 0.8, 0.6, 0.12, "farfield");
    return fs::load_gmsh_mesh(file.path());
  }();
  return mesh;
}

}  // namespace

TEST(SweptVolume, TranslatedQuadSweepsDisplacementDotAreaVector) {
  const flightsim::Vec3 p[4] = {{0, 0, 0}, {1, 0, 0.1}, {1.2, 1, 0}, {0, 0.9, -0.1}};  // non-planar
  const flightsim::Vec3 d{0.3, -0.2, 0.5};
  const auto pg = fs::polygon_geometry(4, [&](int k) { return p[k]; });
  const double v = fs::polygon_swept_volume(4, [&](int k) { return p[k]; }, [&](int k) { return p[k] + d; });
  EXPECT_NEAR(v, flightsim::dot(d, pg.area_vector), 1e-15);
}

TEST(SweptVolume, EveryCellsSweptVolumesCloseUnderALargeRigidStep) {
  const fs::Mesh& m = box_mesh();
  fs::GridGeometry g = fs::make_static_geometry(m);
  fs::place_at_pose(m, tumbling_pose(0.0), g);
  fs::move_to_pose(m, tumbling_pose(0.7), 0.7, fs::bdf1, g);
  std::vector<double> net(m.n_cells(), 0.0);
  double largest = 0.0;
  for (fs::FaceIdx f = 0; f < m.n_faces(); ++f) {
    net[m.faces.owner[f]] += g.swept[f];
    if (f < m.faces.n_interior) net[m.faces.neighbour[f]] -= g.swept[f];
    largest = std::max(largest, std::abs(g.swept[f]));
  }
  EXPECT_GT(largest, 1e-3);  // the faces really moved
  for (fs::CellIdx c = 0; c < m.n_cells(); ++c) ASSERT_NEAR(net[c], 0.0, 1e-15) << "cell " << c;
}

TEST(SweptVolume, UniformTranslationGivesTheFaceNormalSpeed) {
  const fs::Mesh& m = box_mesh();
  fs::GridGeometry g = fs::make_static_geometry(m);
  const flightsim::Vec3 u{0.3, -0.7, 0.2};
  fs::place_at_pose(m, {}, g);
  fs::move_to_pose(m, {0.1 * u, {}}, 0.1, fs::bdf1, g);
  for (fs::FaceIdx f = 0; f < m.n_faces(); ++f) ASSERT_NEAR(g.vn_grid[f], flightsim::dot(u, {g.nx[f], g.ny[f], g.nz[f]}), 1e-13);
}

TEST(Freestream, PreservedOnATumblingAcceleratingGridAfter200Steps) {
  const fs::Mesh& m = box_mesh();
  const fs::Primitive inf{1.0, 0.3, 0.1, -0.2, 1.0 / 1.4};
  fs::FlowSolver solver(m, {}, {.cfl = 1.5, .max_inner = 3, .tolerance = 0.0}, {inf});
  const double dt = 0.02;
  solver.set_pose(tumbling_pose(0.0));
  solver.set_state([&](double, double, double) { return inf; });
  const fs::Conserved qinf = fs::to_conserved(inf, {1.4});
  const double ref[5] = {qinf.rho, qinf.rho_u, qinf.rho_v, qinf.rho_w, qinf.rho_E};
  double max_vn = 0.0;
  for (int n = 1; n <= 200; ++n) {
    (void)solver.advance(dt, tumbling_pose(n * dt));
    for (const double v : solver.geometry().vn_grid) max_vn = std::max(max_vn, std::abs(v));
  }
  double err = 0.0;
  for (int k = 0; k < 5; ++k)
    for (const double v : solver.conserved().c[k]) err = std::max(err, std::abs(v - ref[k]));
  EXPECT_GT(max_vn, 0.5);  // faces move at speeds comparable to the sound speed
  EXPECT_LE(err, 1e-12);
  RecordProperty("max_abs_q_error", std::to_string(err));
  std::printf("freestream: max |q - q_inf| after 200 steps = %.3e (cells %u, max |vn_grid| %.2f)\n", err,
              m.n_cells(), max_vn);
}
