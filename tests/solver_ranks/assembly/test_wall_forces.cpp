// SPDX-License-Identifier: MIT
#include "mesh/gmsh_reader.hpp"
#include "support/test_meshes.hpp"
#include "time/flow_solver.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace fs = flightsim::solver;
namespace ft = flightsim::solver::testing;

namespace {
double norm_diff(const flightsim::Vec3& a, const flightsim::Vec3& b) { return flightsim::norm(a - b); }
}  // namespace

TEST(WallForces, UniformPressureGivesPTimesAreaVectorPerPatchAndNothingNet) {
  ft::TempMesh file("forces");
  ft::write_kuhn_tetra_box(file.path(), 1.0, 0.6, 0.4, 5, 3, 2, 0.2, "wall_side", "wall_lid");
  const fs::Mesh mesh = fs::load_gmsh_mesh(file.path());
  ASSERT_EQ(mesh.patches.size(), 2u);
  const double p0 = 0.8;
  fs::FlowSolver solver(mesh, {}, {}, {{1.0, 0, 0, 0, 1.0 / 1.4}});
  const fs::RigidPose pose{{3.0, -1.0, 2.0}, fs::axis_angle({1.0, 2.0, 0.5}, 0.9)};
  solver.set_pose(pose);
  solver.set_state([&](double, double, double) { return fs::Primitive{1.0, 0, 0, 0, p0}; });
  const flightsim::Vec3 cg = pose.translation + flightsim::Vec3{0.1, 0.2, 0.0};
  const auto forces = solver.wall_forces(cg);
  flightsim::Vec3 net{}, net_moment{};
  for (std::size_t k = 0; k < mesh.patches.size(); ++k) {
    // Reference: p0 times the patch's area vectors in the mesh's own frame (= body frame).
    flightsim::Vec3 s_body{};
    for (fs::FaceIdx f = mesh.patches[k].begin; f < mesh.patches[k].end; ++f)
      s_body += mesh.faces.area[f] * flightsim::Vec3{mesh.faces.nx[f], mesh.faces.ny[f], mesh.faces.nz[f]};
    EXPECT_LT(norm_diff(forces[k].force_body, p0 * s_body), 1e-13) << mesh.patches[k].name;
    net += forces[k].force_inertial;
    net_moment += forces[k].moment_inertial;
  }
  EXPECT_LT(flightsim::norm(net), 1e-13);  // a closed surface under uniform pressure
  EXPECT_LT(flightsim::norm(net_moment), 1e-13);
}
