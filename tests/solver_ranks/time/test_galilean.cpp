// SPDX-License-Identifier: MIT
// Galilean check: a sphere started impulsively at speed U through still air (moving grid, the
// MCD way) feels the same force as the sphere held fixed in a stream -U (fixed grid).
// Translation only; a rotating body is not checked here.
#include "mesh/gmsh_reader.hpp"
#include "support/test_meshes.hpp"
#include "time/flow_solver.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

namespace fs = flightsim::solver;
namespace ft = flightsim::solver::testing;

TEST(Galilean, MovingBodyInStillAirFeelsTheForceOfTheFixedBodyInAStream) {
  ft::TempMesh file("galilean");
  ft::write_sphere_in_box(file.path(), 2.0, 0.5, 0.2, 0.8);
  const fs::Mesh mesh = fs::load_gmsh_mesh(file.path());
  const double u = 0.3, dt = 0.04;
  const int steps = 20;
  // A fixed number of inner iterations, so both frames do exactly the same operations.
  const fs::DualTimeParams time{.cfl = 2.0, .max_inner = 10, .tolerance = 0.0};
  const double p_inf = 1.0 / 1.4;

  // Fixed sphere, stream -U along x.
  const fs::Primitive stream{1.0, -u, 0.0, 0.0, p_inf};
  fs::FlowSolver fixed(mesh, {}, time, {stream});
  fixed.set_pose({});
  fixed.set_state([&](double, double, double) { return stream; });
  // Moving sphere (the whole grid translates at +U), air at rest.
  const fs::Primitive still{1.0, 0.0, 0.0, 0.0, p_inf};
  fs::FlowSolver moving(mesh, {}, time, {still});
  moving.set_pose({});
  moving.set_state([&](double, double, double) { return still; });

  for (int n = 1; n <= steps; ++n) {
    (void)fixed.advance(dt, {});
    (void)moving.advance(dt, {{u * n * dt, 0.0, 0.0}, {}});
  }
  std::size_t wall = 0;
  while (mesh.patches[wall].kind != fs::BoundaryKind::wall) ++wall;
  const flightsim::Vec3 f_fixed = fixed.wall_forces({0, 0, 0})[wall].force_inertial;
  const flightsim::Vec3 f_moving = moving.wall_forces({u * steps * dt, 0, 0})[wall].force_inertial;
  const double diff = flightsim::norm(f_fixed - f_moving) / flightsim::norm(f_fixed);
  std::printf("galilean: %u cells, force fixed (%.6f, %.2e, %.2e), moving (%.6f, %.2e, %.2e), rel. diff %.2e\n",
              mesh.n_cells(), f_fixed.x, f_fixed.y, f_fixed.z, f_moving.x, f_moving.y, f_moving.z, diff);
  EXPECT_LT(f_fixed.x, 0.0);  // drag pushes the sphere downstream (-x): impulsive start transient
  // In ALE form a uniform translation only shifts velocities and vn_grid: the two runs agree to
  // round-off (measured 1.6e-13 with 50 steps on a finer mesh), far below discretisation error.
  EXPECT_LT(diff, 1e-10);
}
