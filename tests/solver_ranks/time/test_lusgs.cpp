// SPDX-License-Identifier: MIT
// The LU-SGS inner solver (time/lusgs.hpp) against the two-stage Runge-Kutta one: both iterate
// on the same discrete equations R*(q) = 0 of a physical step, so converged they give the same
// state; LU-SGS gets there in fewer residual evaluations; and, being ALE, it keeps a uniform
// stream uniform on a moving grid. The first two in a closed box (slip walls on every side):
// with far-field faces neither scheme drops the residual below about 0.1 (the far-field ghost
// switches between inflow and outflow states where the normal velocity changes sign).
#include "mesh/gmsh_reader.hpp"
#include "support/test_meshes.hpp"
#include "time/flow_solver.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace fs = flightsim::solver;
namespace ft = flightsim::solver::testing;

namespace {

fs::Mesh jittered_box(const std::string& boundary) {
  ft::TempMesh file("lusgs_box");
  ft::write_kuhn_tetra_box(file.path(), 1.0, 0.8, 0.6, 7, 5, 4, 0.25, boundary);
  return fs::load_gmsh_mesh(file.path());
}
const fs::Mesh& closed_box() {
  static const fs::Mesh m = jittered_box("wall_all");
  return m;
}
const fs::Mesh& open_box() {
  static const fs::Mesh m = jittered_box("farfield");
  return m;
}

fs::RigidPose pose_at(double t) {
  return {{0.2 * t + 0.5 * t * t, -0.1 * t, 0.05 * t}, fs::axis_angle({0.2, 1, 0.4}, 0.6 * t + 0.3 * t * t)};
}

fs::Primitive pulse(double x, double y, double z) {
  const double r2 = (x - 0.4) * (x - 0.4) + (y - 0.4) * (y - 0.4) + (z - 0.3) * (z - 0.3);
  return {1.0 + 0.2 * std::exp(-20 * r2), 0.1 * y, -0.05 * x, 0.0, 1.0 / 1.4 + 0.3 * std::exp(-30 * r2)};
}

const fs::BoundaryData stream{{1.0, 0.3, 0.0, 0.0, 1.0 / 1.4}};
constexpr double dt = 0.05;

fs::DualTimeParams params(fs::InnerScheme inner, int max_inner, double tolerance) {
  fs::DualTimeParams p{.inner = inner, .max_inner = max_inner, .tolerance = tolerance};
  p.cfl = inner == fs::InnerScheme::lusgs ? fs::DualTimeParams::lusgs_default_cfl : 2.5;
  return p;
}

// Two steps on the tumbling grid (the second one BDF2); returns the second step's stats.
fs::InnerStats two_steps(fs::FlowSolver& s) {
  s.set_pose(pose_at(0.0));
  s.set_state(pulse);
  (void)s.advance(dt, pose_at(dt));
  return s.advance(dt, pose_at(2 * dt));
}

double max_rel_diff(const fs::Field5& a, const fs::Field5& b, fs::CellIdx n) {
  double scale = 0.0, diff = 0.0;
  for (int k = 0; k < 5; ++k)
    for (fs::CellIdx i = 0; i < n; ++i) {
      scale = std::max(scale, std::abs(a.c[k][i]));
      diff = std::max(diff, std::abs(a.c[k][i] - b.c[k][i]));
    }
  return diff / scale;
}

}  // namespace

TEST(Lusgs, ConvergesToTheStateRungeKuttaConvergesTo) {
  constexpr double drop = 1e-9;
  fs::FlowSolver rk(closed_box(), {}, params(fs::InnerScheme::rk2, 5000, drop), stream);
  fs::FlowSolver lu(closed_box(), {}, params(fs::InnerScheme::lusgs, 5000, drop), stream);
  const fs::InnerStats a = two_steps(rk), b = two_steps(lu);
  const double diff = max_rel_diff(rk.conserved(), lu.conserved(), closed_box().n_owned);
  std::printf("converged to %.0e: rk2 %d iterations, lusgs %d; max |q_lusgs - q_rk2| / max |q| = %.2e\n", drop,
              a.iterations, b.iterations, diff);
  ASSERT_LE(a.residual_last, drop * a.residual_first);
  ASSERT_LE(b.residual_last, drop * b.residual_first);
  EXPECT_LT(diff, 1e-8);
  // One step is not zero work: the two differ from the previous step's state by far more.
  EXPECT_GT(max_rel_diff(rk.conserved(), rk.previous(), closed_box().n_owned), 1e-3);
}

TEST(Lusgs, ReachesTheSameDropWithLessThanHalfTheResiduals) {
  for (const double drop : {1e-2, 1e-3}) {
    fs::FlowSolver rk(closed_box(), {}, params(fs::InnerScheme::rk2, 1000, drop), stream);
    fs::FlowSolver lu(closed_box(), {}, params(fs::InnerScheme::lusgs, 1000, drop), stream);
    const fs::InnerStats a = two_steps(rk), b = two_steps(lu);
    // Residual evaluations: two an iteration for rk2, one for LU-SGS (its sweeps cost about
    // half of one: solver_bench's inner comparison measures the time).
    const int rk_residuals = 2 * a.iterations, lu_residuals = b.iterations;
    std::printf("drop %.0e: rk2 %d residuals, lusgs %d\n", drop, rk_residuals, lu_residuals);
    ASSERT_LE(b.residual_last, drop * b.residual_first);
    EXPECT_LE(2 * lu_residuals, rk_residuals);  // measured: 8 against 26 (1e-2), 13 against 38 (1e-3)
  }
}

TEST(Lusgs, KeepsAUniformStreamOnATumblingGrid) {
  fs::FlowSolver s(open_box(), {}, params(fs::InnerScheme::lusgs, 6, 0.0), stream);
  s.set_pose(pose_at(0.0));
  s.set_state([](double, double, double) { return stream.freestream; });
  for (int n = 1; n <= 5; ++n) (void)s.advance(dt, pose_at(n * dt));
  double worst = 0.0;
  const fs::Primitive& w = stream.freestream;
  for (fs::CellIdx i = 0; i < open_box().n_owned; ++i) {
    const fs::Primitive q = s.primitive(i);
    worst = std::max({worst, std::abs(q.rho - w.rho), std::abs(q.u - w.u), std::abs(q.v), std::abs(q.w), std::abs(q.p - w.p)});
  }
  std::printf("uniform stream after 5 LU-SGS steps on a tumbling grid: max deviation %.2e\n", worst);
  EXPECT_LT(worst, 1e-12);
}

// Newton-Krylov (FGMRES preconditioned by the LU-SGS sweeps) solves the same equations: converged,
// the same state. First order: the finite-difference Jacobian needs a differentiable residual.
TEST(NewtonKrylov, ConvergesToTheStateLusgsConvergesTo) {
  constexpr double drop = 1e-9;
  fs::SchemeParams first_order;
  first_order.reconstruction = fs::Reconstruction::first_order;
  fs::DualTimeParams nk = params(fs::InnerScheme::lusgs, 5000, drop);
  nk.inner = fs::InnerScheme::newton_krylov;
  fs::FlowSolver lu(closed_box(), first_order, params(fs::InnerScheme::lusgs, 5000, drop), stream);
  fs::FlowSolver newton(closed_box(), first_order, nk, stream);
  const fs::InnerStats a = two_steps(lu), b = two_steps(newton);
  const double diff = max_rel_diff(lu.conserved(), newton.conserved(), closed_box().n_owned);
  std::printf("converged to %.0e: lusgs %d iterations, newton_krylov %d (%d Krylov vectors); max diff / max |q| = %.2e\n",
              drop, a.iterations, b.iterations, b.krylov_vectors, diff);
  ASSERT_LE(b.residual_last, drop * b.residual_first);
  EXPECT_LT(diff, 1e-8);
  EXPECT_GT(max_rel_diff(newton.conserved(), newton.previous(), closed_box().n_owned), 1e-3);
}

// Where the physical step is long against the acoustic time of a cell (the flights' c dt / h is
// in the hundreds) the sweeps alone damp the long pressure waves slowly; the Krylov space does
// not. Counted in residual evaluations (a Newton iteration's own and one per Krylov vector; each
// vector's sweep pair costs about what an LU-SGS iteration's does).
TEST(NewtonKrylov, NeedsFewerResidualsThanLusgsAtALargeAcousticCfl) {
  fs::SchemeParams first_order;
  first_order.reconstruction = fs::Reconstruction::first_order;
  const double long_dt = 20.0;  // c dt / h about 150 on this box
  for (const double drop : {1e-2, 1e-3}) {
    fs::DualTimeParams nk = params(fs::InnerScheme::lusgs, 5000, drop);
    nk.inner = fs::InnerScheme::newton_krylov;
    auto second_step = [&](fs::FlowSolver& s) {
      s.set_pose(pose_at(0.0));
      s.set_state(pulse);
      (void)s.advance(long_dt, pose_at(0.0));
      return s.advance(long_dt, pose_at(0.0));
    };
    fs::FlowSolver lu(closed_box(), first_order, params(fs::InnerScheme::lusgs, 5000, drop), stream);
    fs::FlowSolver newton(closed_box(), first_order, nk, stream);
    const fs::InnerStats a = second_step(lu), b = second_step(newton);
    const int nk_residuals = b.iterations + b.krylov_vectors;
    std::printf("dt %.0f, drop %.0e: lusgs %d residuals, newton_krylov %d (%d iterations)\n", long_dt, drop, a.iterations,
                nk_residuals, b.iterations);
    ASSERT_LE(a.residual_last, drop * a.residual_first);
    ASSERT_LE(b.residual_last, drop * b.residual_first);
    EXPECT_LT(2 * nk_residuals, a.iterations);  // measured: 190 against 515 (1e-2), 371 against 1278 (1e-3)
  }
}

// The multigrid correction (time/multigrid.hpp) on a box big enough for two coarse levels
// (23 040 cells: 2 880 and 360), first order so that the converged state is unique.
struct MultigridStep {
  fs::InnerStats stats;
  fs::Field5 q;
};
MultigridStep multigrid_step(int levels, double dt, double drop) {
  static const fs::Mesh box = [] {
    ft::TempMesh file("lusgs_big_box");
    ft::write_kuhn_tetra_box(file.path(), 1.0, 0.8, 0.6, 20, 16, 12, 0.25, "wall_all");
    return fs::load_gmsh_mesh(file.path());
  }();
  fs::SchemeParams first_order{};
  first_order.reconstruction = fs::Reconstruction::first_order;
  fs::DualTimeParams p = params(fs::InnerScheme::lusgs, 5000, drop);
  p.multigrid_levels = levels;
  fs::FlowSolver s(box, first_order, p, stream);
  s.set_pose(pose_at(0.0));
  s.set_state(pulse);
  const fs::InnerStats st = s.advance(dt, pose_at(0.1));
  return {st, s.conserved()};
}

TEST(Lusgs, MultigridConvergesToTheSameState) {
  constexpr double drop = 1e-9;
  const MultigridStep a = multigrid_step(0, 0.2, drop), b = multigrid_step(1, 0.2, drop), c = multigrid_step(2, 0.2, drop);
  const fs::CellIdx n = static_cast<fs::CellIdx>(a.q.c[0].size());
  const double d1 = max_rel_diff(a.q, b.q, n), d2 = max_rel_diff(a.q, c.q, n);
  std::printf("to %.0e: lusgs %d iterations, 1 level %d, 2 levels %d; max |q - q_lusgs| / max |q| %.2e, %.2e\n", drop,
              a.stats.iterations, b.stats.iterations, c.stats.iterations, d1, d2);
  for (const MultigridStep* m : {&a, &b, &c}) ASSERT_LE(m->stats.residual_last, drop * m->stats.residual_first);
  EXPECT_LT(d1, 5e-8);  // measured 1.6e-8 and 1.5e-8: the tolerance's
  EXPECT_LT(d2, 5e-8);
}

TEST(Lusgs, MultigridTakesFewerIterationsOnAStiffStep) {
  // c dt / h about 40 (the flights' are 100-150): the long waves are what the sweeps leave.
  constexpr double drop = 1e-2, stiff_dt = 2.0;
  const MultigridStep a = multigrid_step(0, stiff_dt, drop), b = multigrid_step(1, stiff_dt, drop),
                      c = multigrid_step(2, stiff_dt, drop);
  std::printf("to %.0e at dt %.1f: lusgs %d iterations, 1 level %d, 2 levels %d\n", drop, stiff_dt, a.stats.iterations,
              b.stats.iterations, c.stats.iterations);
  for (const MultigridStep* m : {&a, &b, &c}) ASSERT_LE(m->stats.residual_last, drop * m->stats.residual_first);
  EXPECT_LT(2 * b.stats.iterations, a.stats.iterations);  // measured 120, 42, 21
  EXPECT_LT(c.stats.iterations, b.stats.iterations);
}
