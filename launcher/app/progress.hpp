// SPDX-License-Identifier: MIT
// The launcher's one live progress line: step, sim time, steps/s, ETA, and what a long step
// is doing (the solver's substeps with resolved rotors).
#pragma once

#include <cstdint>
#include <string>

namespace flightsim::launcher {

struct Progress {
  std::int64_t step = 0;
  std::int64_t steps = 0;
  double dt_s = 0.0;
  double steps_per_s = 0.0;
  std::string detail{};  // e.g. "solver substep 12/58", empty between steps
  std::string note{};    // shown throughout, e.g. "restart 1 from step 400"
};

// e.g. "step 420/1000 (42%)  t = 0.840 s  512 steps/s  ETA 0:01", or for a slow run
// "step 3/500 (  1%)  t = 0.060 s  0.015 steps/s  ETA 551:07  solver substep 12/58"
[[nodiscard]] std::string progress_line(const Progress& p);

}  // namespace flightsim::launcher
