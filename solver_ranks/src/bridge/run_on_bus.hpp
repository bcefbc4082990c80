// SPDX-License-Identifier: MIT
#pragma once
// The flow solver's part of the step protocol (DESIGN §2) on one rank: wait state(0); per step
// publish forces(n) from q^n, wait rotor_cmd(n) and state(n+1), move the grid to the new pose
// and advance. VTU every solver.euler.output_every steps, checkpoints every run.checkpoint_every_s.
#include "scenario/scenario.hpp"
#include "util/process_options.hpp"

namespace flightsim::solver {

// Returns the process exit code: 0, or 3 after a numerical breakdown (RunFailure, reported and
// written to <out>/flow/failure on every rank). Throws for bus and input errors.
int run_on_bus(const scenario::Scenario& s, const util::ProcessOptions& opt, int rank, int ranks);

}  // namespace flightsim::solver
