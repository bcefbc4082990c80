// SPDX-License-Identifier: MIT
#pragma once
// The step protocol, written once (DESIGN §2): wait state(0); per step n publish the loads of
// q^n, wait the command of n and state(n + 1), advance. The solver ranks on the bus, the
// fixture and the captive spin tool are this loop over different ports and models.
#include "flight/flight_model.hpp"
#include "flight/step_port.hpp"

#include <cstdint>

namespace flightsim::solver {

struct FlightDriverOptions {
  std::int64_t steps = 0;
  // Also the loads of the last state (a captive run reads them; on the bus nobody waits for them).
  bool loads_after_last_step = false;
  bool log_steps = false;  // one line per step (rank 0)
  // Go on from the checkpoint of this step (FlightModel::resume) instead of starting at 0.
  std::int64_t resume_at = -1;
  // A checkpoint (FlightModel::checkpoint) every this many steps (0: none), as every process of
  // the run saves its part (run.checkpoint_every_s); and one wherever the port says the run stops.
  std::int64_t checkpoint_every = 0;
};

// Returns the process exit code: 0 (also after a stop the port asked for, once the checkpoint of
// that step is written), or 3 after a StepFailure (reported as "failed" on the port).
// Port errors (timeouts, protocol) propagate.
int fly(StepPort& port, FlightModel& model, const FlightDriverOptions& options);

}  // namespace flightsim::solver
