// SPDX-License-Identifier: MIT
// The blades' sections as the solver sees them (issue 23): a NACA 0012 between slip walls in a
// steady stream, at the resolved blades' coarse wall size (chord / 4) and at chord / 8. What it
// checks, measured when it was written (2026-12-24):
//   - the face-neighbour least-squares gradients cannot run unlimited: from a converged
//     first-order flow the reconstruction breaks down within 10 iterations (so the limiter is
//     always on, and it clips the leading edge's suction peak: c_d 0.065 at chord / 4);
//   - over node neighbours the unlimited scheme is stable and lifts as potential flow does
//     (c_l 0.755 at 6 deg and M 0.3, Prandtl-Glauert on the thick-section slope: about 0.75);
//   - its drag is then set by the leading edge's cells: 0.033 with meshgen's 12 elements per
//     turn of curvature, 0.0023 with 24 (the target is 0.005);
//   - with a limiter, Venkatakrishnan's (K 10) keeps a third of Barth-Jespersen's drag;
//   - at the M 0.5 and 1.25 deg, chord / 4 with 36 elements a turn keeps c_d under
//     0.005 (0.0040), its c_l 0.1800 is 4.5 % over chord / 32's 0.1722 (the 2 % is met
//     from chord / 8; solver_ranks/README.md, "Walls, gradients and limiters").
#include "support/airfoil_section.hpp"
#include "time/flow_solver.hpp"

#include <gtest/gtest.h>

#include <cstdio>

namespace fs = flightsim::solver;
namespace ft = flightsim::solver::testing;

namespace {

ft::AirfoilCase section(double wall_size, int curvature_points, double alpha_deg, double mach) {
  ft::AirfoilCase c;
  c.mesh.wall_size = wall_size;
  c.mesh.curvature_points = curvature_points;
  c.alpha_deg = alpha_deg;
  c.mach = mach;
  c.start_iterations = 300;
  c.iterations = 3000;
  return c;
}

// The scheme that converges unlimited on tetrahedra: gradients over node neighbours.
ft::AirfoilCase unlimited_over_nodes(double wall_size, int curvature_points, double alpha_deg, double mach) {
  ft::AirfoilCase c = section(wall_size, curvature_points, alpha_deg, mach);
  c.scheme.reconstruction = fs::Reconstruction::unlimited;
  c.scheme.gradients = fs::GradientScheme::least_squares_nodes;
  return c;
}

void print(const char* what, const ft::AirfoilResult& r) {
  std::printf("%s: %u cells, c_l %.4f, c_d %.5f, residual drop %.2e after %d iterations\n", what, r.cells, r.cl, r.cd,
              r.residual_drop, r.iterations);
}

}  // namespace

TEST(AirfoilSection, FaceNeighbourGradientsBreakDownUnlimited) {
  ft::AirfoilCase c = section(0.25, 12, 6.0, 0.3);
  c.scheme.reconstruction = fs::Reconstruction::unlimited;
  c.iterations = 100;
  EXPECT_THROW((void)ft::run_airfoil_section(c), fs::NumericalBreakdown);
}

TEST(AirfoilSection, NodeNeighbourGradientsUnlimitedConvergeWithPotentialLift) {
  const ft::AirfoilCase c = unlimited_over_nodes(0.125, 24, 6.0, 0.3);
  const ft::AirfoilResult r = ft::run_airfoil_section(c);
  print("chord/8, 24 per turn, unlimited, node gradients", r);
  EXPECT_LT(r.residual_drop, 1e-5);           // measured 6.4e-7
  EXPECT_NEAR(r.cl, 0.75, 0.02 * 0.75);       // measured 0.7555
  EXPECT_LT(std::abs(r.cd), 0.005);           // measured 0.0023
}

TEST(AirfoilSection, LeadingEdgeCellsSetTheDrag) {
  ft::AirfoilCase c = unlimited_over_nodes(0.125, 12, 6.0, 0.3);
  c.iterations = 1500;
  const ft::AirfoilResult r = ft::run_airfoil_section(c);
  print("chord/8, 12 per turn, unlimited, node gradients", r);
  EXPECT_GT(r.cd, 0.02);   // measured 0.0328: meshgen's curvature sizing is too coarse at the leading edge
  EXPECT_LT(r.cl, 0.70);   // measured 0.677
}

TEST(AirfoilSection, VenkatakrishnanKeepsLessDragThanBarthJespersen) {
  ft::AirfoilCase c = section(0.25, 24, 1.25, 0.5);
  c.scheme.gradients = fs::GradientScheme::least_squares_nodes;
  const ft::AirfoilResult bj = ft::run_airfoil_section(c);
  print("chord/4, Barth-Jespersen", bj);
  c.scheme.limiter = {.kind = fs::LimiterKind::venkatakrishnan, .k = 10.0};
  const ft::AirfoilResult vk = ft::run_airfoil_section(c);
  print("chord/4, Venkatakrishnan K 10", vk);
  EXPECT_LT(vk.cd, 0.5 * bj.cd);
  EXPECT_LT(vk.cd, 0.012);           // measured 0.0095
  EXPECT_LT(vk.residual_drop, 1e-3);  // measured 2.4e-5: the differentiable limiter converges
}

TEST(AirfoilSection, AtMachHalfTheBladesCoarseSizeKeepsDragUnderTheTarget) {
  const ft::AirfoilCase c = unlimited_over_nodes(0.25, 36, 1.25, 0.5);
  const ft::AirfoilResult r = ft::run_airfoil_section(c);
  print("chord/4, 36 per turn, M 0.5, 1.25 deg, unlimited, node gradients", r);
  EXPECT_LT(r.residual_drop, 1e-3);               // measured 1.7e-4
  EXPECT_LT(std::abs(r.cd), 0.005);                // measured 0.0040 (issue 23: at most 0.005)
  constexpr double cl_chord_32 = 0.1722;           // the same scheme at chord / 32 (airfoil_section)
  EXPECT_NEAR(r.cl, cl_chord_32, 0.06 * cl_chord_32);  // measured +4.5 %: the 2 % needs chord / 8
}
