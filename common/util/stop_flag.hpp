// SPDX-License-Identifier: MIT
// Ctrl-C / SIGTERM handling without a signal handler doing work: the signals are blocked
// in every thread and a dedicated thread waits for them with sigwait (STYLE: no I/O in
// handlers). Call block_stop_signals() first thing in main, before DDS or MPI start threads.
#pragma once

#include <chrono>

#include <atomic>

namespace flightsim::util {

// Blocks SIGINT, SIGTERM, SIGHUP and SIGUSR1 in the calling thread (inherited by threads it
// starts) and starts the watcher thread. Idempotent.
void block_stop_signals();

// True once one of those signals arrived.
[[nodiscard]] bool stop_requested() noexcept;

// The signal number that asked for the stop, 0 if none.
[[nodiscard]] int stop_signal() noexcept;

// For the processes of a run that stop with a checkpoint (dynamics_svc, control_svc, the solver
// ranks, the recorder): the first SIGINT, SIGTERM or SIGHUP asks for a stop at the next step,
// coordinated over the bus (bus/run_stop.hpp), as when a cluster's time limit signals every
// process of the run at once. They stop at once on SIGUSR1 (what the launcher sends when it ends
// a failed run; mpirun forwards it to the ranks), on a second signal a second or more after the
// first (mpirun passes a SIGTERM on to ranks that got their own), or when the first is older
// than `grace`.
void stop_with_checkpoint_first(std::chrono::milliseconds grace) noexcept;

// True when waiting must end now: a signal arrived and the process does not stop with a
// checkpoint first, or one of the conditions above.
[[nodiscard]] bool stop_now() noexcept;

}  // namespace flightsim::util
