// SPDX-License-Identifier: MIT
#pragma once
// The flow solver's dual time stepping parameters, declared once: the solver takes them, the
// scenario holds them (solver.euler: cfl, max_inner, tolerance) with these defaults. BDF2 in
// physical time, each step solved by pseudo-time iterations of a two-stage Runge-Kutta scheme
// with local pseudo-time steps. Header-only, no dependencies.
namespace flightsim::solver {

struct DualTimeParams {
  double cfl = 2.5;            // pseudo-time CFL number of the inner iterations
  int max_inner = 20;          // inner iteration limit per physical step
  double tolerance = 1e-3;     // stop when the inner residual has dropped by this factor
  double rk_alpha1 = 0.35;     // first-stage coefficient of the two-stage scheme: 0.35 with CFL 2.5
                               // converges about twice as fast as 0.5 with CFL 2; 0.5 with CFL 2.5
                               // let the sphere demo's residual grow until it broke down
  bool second_order_time = true;  // BDF2 after the first step (BDF1 on the first)
  // Start each step's inner iterations from q^n with every turning zone's disturbance of the
  // free stream turned with the zone (time/turned_start.hpp); false: from q^n as it is.
  bool turned_start = true;

  bool operator==(const DualTimeParams&) const = default;
};

}  // namespace flightsim::solver
