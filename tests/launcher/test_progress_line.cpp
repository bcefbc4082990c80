// SPDX-License-Identifier: MIT
// The launcher's live progress line, fast runs and slow ones (resolved rotors: a step takes a
// minute, the solver's substep shown).
#include "progress.hpp"

#include <gtest/gtest.h>

namespace flightsim::launcher {
namespace {

TEST(ProgressLine, FastRun) {
  EXPECT_EQ(progress_line({.step = 420, .steps = 1000, .dt_s = 0.002, .steps_per_s = 512.0}),
            "step 420/1000 ( 42%)  t = 0.840 s  512 steps/s  ETA 0:01");
}

TEST(ProgressLine, SlowRunShowsItsRateAndWhatTheSolverIsDoing) {
  const Progress p{.step = 3, .steps = 500, .dt_s = 0.02, .steps_per_s = 0.015, .detail = "solver substep 12/58"};
  EXPECT_EQ(progress_line(p), "step 3/500 (  1%)  t = 0.060 s  0.015 steps/s  ETA 552:13  solver substep 12/58");
}

TEST(ProgressLine, BeforeTheFirstStep) {
  EXPECT_EQ(progress_line({.step = 0, .steps = 2, .dt_s = 0.02}), "step 0/2 (  0%)  t = 0.000 s  0 steps/s  ETA --:--");
}

}  // namespace
}  // namespace flightsim::launcher
