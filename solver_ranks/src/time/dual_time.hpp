// SPDX-License-Identifier: MIT
#pragma once
// Dual time stepping: its parameters (common/solver_params) and one step's convergence.
#include "solver_params/dual_time_params.hpp"

#include <cstdint>

namespace flightsim::solver {

// Convergence of one physical step's inner iterations (logged by the caller).
struct InnerStats {
  int iterations = 0;
  double residual_first = 0.0;  // RMS of the unsteady density residual / V, first iteration
  double residual_last = 0.0;
  std::uint64_t first_order_faces = 0;
  int krylov_vectors = 0;  // newton_krylov: FGMRES vectors over the step (a residual and a sweep each)
};

}  // namespace flightsim::solver
