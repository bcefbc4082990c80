// SPDX-License-Identifier: MIT
// A prolate spheroid (a = 1, b = c = 0.5) at incidence in a steady subsonic stream: in inviscid
// flow it feels no force (d'Alembert) but Munk's moment, which turns it broadside to the stream,
// M = q Vol (k2 - k1) sin 2 alpha with Lamb's added-mass factors of the spheroid (Lamb,
// Hydrodynamics, art. 373; Munk 1924). It is what makes a cabin directionally unstable: the
// octorotor's cabin in sideslip yaws away from the wind in the 003 turns (README, "The three
// studies"), and this test checks that the solver gives the moment of potential flow there.
// Measured when written (2026-12-25; 34 620 cells, wall size b / 5, M 0.2, 10 deg, 600 LU-SGS
// iterations with node gradients unlimited, 16 s): the moment 0.945 of Munk's, settled to 1e-3
// over the last 100 iterations, the force 0.047 of q pi b^2 (the scheme's entropy wake); the
// rms residual stalls at a drop of 1.4e-2 there, so the test asserts the settled moment instead.
#include "mesh/gmsh_reader.hpp"
#include "support/test_meshes.hpp"
#include "time/flow_solver.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

namespace fs = flightsim::solver;

namespace {

constexpr double semi_a = 1.0, semi_b = 0.5;

// Lamb's factors of a prolate spheroid: k1 along its axis, k2 across it.
struct AddedMass {
  double k1, k2;
};
AddedMass lamb_factors(double a, double b) {
  const double e = std::sqrt(1.0 - b * b / (a * a));
  const double log_term = std::log((1.0 + e) / (1.0 - e));
  const double alpha0 = 2.0 * (1.0 - e * e) / (e * e * e) * (0.5 * log_term - e);
  const double beta0 = 1.0 / (e * e) - (1.0 - e * e) / (2.0 * e * e * e) * log_term;
  return {alpha0 / (2.0 - alpha0), beta0 / (2.0 - beta0)};
}

struct SpheroidResult {
  unsigned cells = 0;
  double moment_ratio = 0.0;  // M_z / (q Vol (k2 - k1) sin 2 alpha) with Munk's sign
  double force_ratio = 0.0;   // |F| / (q pi b^2): force against the frontal area's
  double residual_drop = 0.0;
  double moment_change = 0.0;  // of moment_ratio over the last 100 iterations
};

SpheroidResult fly_spheroid(double h, double mach, double alpha_deg, int iterations) {
  fs::testing::TempMesh file("spheroid");
  fs::testing::write_spheroid_in_sphere(file.path(), semi_a, semi_b, 15.0 * semi_a, h, 0.2, 2.0);
  const fs::Mesh mesh = fs::load_gmsh_mesh(file.path());
  const double a = alpha_deg * std::numbers::pi / 180.0;
  fs::SchemeParams scheme;
  const fs::Primitive inf{1.0, mach * std::cos(a), mach * std::sin(a), 0.0, 1.0 / scheme.roe.gamma};
  constexpr int chunk = 10;
  fs::DualTimeParams time{.inner = fs::InnerScheme::lusgs, .cfl = 1000.0, .max_inner = chunk, .tolerance = 1e-30};
  time.second_order_time = false;
  // First order to a developed flow, then the scheme that converges unlimited on tetrahedra
  // (gradients over node neighbours; solver_ranks/README.md, "Walls, gradients and limiters").
  scheme.reconstruction = fs::Reconstruction::first_order;
  scheme.gradients = fs::GradientScheme::least_squares_nodes;
  fs::FlowSolver solver(mesh, scheme, time, {inf});
  solver.set_pose({});
  solver.set_state([&](double, double, double) { return inf; });
  for (int done = 0; done < 200; done += chunk) (void)solver.advance(1e6, {});
  solver.set_reconstruction(fs::Reconstruction::unlimited);
  const fs::GridGeometry& g = solver.geometry();
  auto rms = [&] {
    double s = 0.0;
    const auto& r = solver.steady_residual().c[0];
    for (fs::CellIdx i = 0; i < mesh.n_owned; ++i) s += (r[i] / g.volume[i]) * (r[i] / g.volume[i]);
    return std::sqrt(s / mesh.n_owned);
  };
  std::size_t wall = 0;
  for (std::size_t k = 0; k < mesh.patches.size(); ++k)
    if (mesh.patches[k].name == "wall_body") wall = k;
  const AddedMass k = lamb_factors(semi_a, semi_b);
  const double q = 0.5 * mach * mach;  // rho_inf = 1
  const double volume = 4.0 / 3.0 * std::numbers::pi * semi_a * semi_b * semi_b;
  // The stream (cos a, sin a) meets the nose at -x from below; Munk's moment lifts that nose
  // (turns -x towards +y): negative about z.
  const double munk = -q * volume * (k.k2 - k.k1) * std::sin(2.0 * a);
  SpheroidResult out;
  out.cells = mesh.n_cells();
  double largest = 0.0, ratio_before = 0.0;
  for (int done = chunk; done <= iterations; done += chunk) {
    (void)solver.advance(1e6, {});
    const double now = rms();
    largest = std::max(largest, now);
    out.residual_drop = now / largest;
    if (done == iterations - 100) ratio_before = solver.wall_forces({0.0, 0.0, 0.0})[wall].moment_inertial.z / munk;
  }
  const fs::PatchForce f = solver.wall_forces({0.0, 0.0, 0.0})[wall];
  out.moment_ratio = f.moment_inertial.z / munk;
  out.moment_change = out.moment_ratio - ratio_before;
  out.force_ratio = norm(f.force_inertial) / (q * std::numbers::pi * semi_b * semi_b);
  std::printf("spheroid h %.3f, M %.2f, alpha %.1f deg: %u cells, M_z %.5f (Munk %.5f, ratio %.3f), "
              "|F| / (q pi b^2) %.4f, residual drop %.1e, ratio's change over the last 100 iterations %.1e\n",
              h, mach, alpha_deg, out.cells, f.moment_inertial.z, munk, out.moment_ratio, out.force_ratio,
              out.residual_drop, out.moment_change);
  return out;
}

}  // namespace

TEST(MunkMoment, LambsFactorsOfASpheroidOfAspectTwo) {
  const AddedMass k = lamb_factors(2.0, 1.0);  // Lamb's table: 0.210 and 0.704
  EXPECT_NEAR(k.k1, 0.210, 5e-4);
  EXPECT_NEAR(k.k2, 0.704, 5e-4);
}

TEST(MunkMoment, SpheroidAtIncidenceFeelsPotentialFlowsMomentAndLittleForce) {
  const SpheroidResult r = fly_spheroid(0.1, 0.2, 10.0, 600);
  EXPECT_LT(std::abs(r.moment_change), 0.005);
  EXPECT_NEAR(r.moment_ratio, 1.0, 0.1);
  EXPECT_LT(r.force_ratio, 0.05);
}
