// SPDX-License-Identifier: MIT
#pragma once
// The flow solver's dual time stepping parameters, declared once: the solver takes them, the
// scenario holds them (solver.euler: inner, cfl, max_inner, tolerance, multigrid_levels, krylov_vectors) with these defaults. BDF2
// in physical time, each step solved by pseudo-time iterations: a two-stage Runge-Kutta scheme
// with local pseudo-time steps, or matrix-free LU-SGS. Header-only, no dependencies.
namespace flightsim::solver {

// rk2: explicit, two residuals an iteration; lusgs: implicit (symmetric Gauss-Seidel sweeps of
// the approximately factored Jacobian), one residual and two sweeps an iteration, at pseudo-time
// CFL numbers in the hundreds; newton_krylov: an inexact Newton iteration, its linear system
// solved matrix-free by FGMRES with LU-SGS sweeps as the preconditioner (a residual and a sweep
// pair per Krylov vector), for schemes that are differentiable (first order, unlimited).
enum class InnerScheme : unsigned char { rk2, lusgs, newton_krylov };

struct DualTimeParams {
  InnerScheme inner = InnerScheme::rk2;
  double cfl = 2.5;            // pseudo-time CFL number of the inner iterations (rk2's default)
  int max_inner = 20;          // inner iteration limit per physical step
  double tolerance = 1e-3;     // stop when the inner residual has dropped by this factor
  double rk_alpha1 = 0.35;     // first-stage coefficient of the two-stage scheme: 0.35 with CFL 2.5
                               // converges about twice as fast as 0.5 with CFL 2; 0.5 with CFL 2.5
                               // let the sphere demo's residual grow until it broke down
  double lusgs_omega = 1.0;    // LU-SGS spectral radius factor (>= 1: diagonally dominant; 1 converged fastest)
  int multigrid_levels = 0;   // lusgs: coarse levels of the agglomeration multigrid correction (0: none)
  int krylov_vectors = 20;     // newton_krylov: FGMRES vectors per Newton iteration (each a residual and an LU-SGS sweep)
  bool second_order_time = true;  // BDF2 after the first step (BDF1 on the first)
  // Start each step's inner iterations from q^n with every turning zone's disturbance of the
  // free stream turned with the zone (time/turned_start.hpp); false: from q^n as it is.
  bool turned_start = true;

  bool operator==(const DualTimeParams&) const = default;
  static constexpr double lusgs_default_cfl = 1000.0;  // when a file asks for lusgs (or newton_krylov) without a cfl
};

}  // namespace flightsim::solver
