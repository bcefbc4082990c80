// SPDX-License-Identifier: MIT
#include "flight/flight_driver.hpp"

#include <spdlog/spdlog.h>

#include <chrono>
#include <string>

namespace flightsim::solver {

int fly(StepPort& port, FlightModel& model, const FlightDriverOptions& options) {
  using clock = std::chrono::steady_clock;
  double bus_s = 0.0;
  const auto waited = [&](clock::time_point since) { bus_s += std::chrono::duration<double>(clock::now() - since).count(); };
  const std::int64_t first = options.resume_at >= 0 ? options.resume_at : 0;
  port.beat("waiting", -1, "for state of step " + std::to_string(first));
  auto t = clock::now();
  BodyState now = port.wait_state(first);
  waited(t);
  if (options.resume_at >= 0) model.resume(now);
  else model.start(now);
  for (std::int64_t n = first; n < options.steps; ++n) {
    port.beat("running", n);
    const std::vector<PartLoad> parts = model.loads(now);
    port.publish_loads(n, now.time_s, parts);
    model.observe(now);
    t = clock::now();
    const std::vector<RotorCommand> commands = port.wait_commands(n);
    waited(t);
    model.command(now, commands);
    t = clock::now();
    const BodyState next = port.wait_state(n + 1);
    waited(t);
    try {
      // A long step (resolved rotors' substeps): "computing" beats keep the other processes' waits open.
      const auto progress = [&](int k, int m) {
        port.beat("computing", n, "substep " + std::to_string(k) + "/" + std::to_string(m));
      };
      const StepReport r = model.advance(now, next, progress);
      if (options.log_steps)
        spdlog::info("step {}: {} inner iterations, residual {:.3e} -> {:.3e}", n + 1, r.inner_iterations,
                     r.residual_first, r.residual_last);
    } catch (const StepFailure& f) {
      spdlog::error("solver stopped at step {}: {}", n + 1, f.what());
      port.beat("failed", n, f.what());
      return 3;
    }
    now = next;
    model.stepped(now);
    const bool stop = now.step < options.steps && port.stop_at(now.step);
    if (stop || (options.checkpoint_every > 0 && now.step % options.checkpoint_every == 0 && now.step < options.steps))
      model.checkpoint(now);
    if (stop) {
      spdlog::info("stopped at step {} as the run asked, its checkpoint written", now.step);
      port.beat("stopped", now.step);
      port.finish();
      return 0;
    }
  }
  if (options.loads_after_last_step) port.publish_loads(options.steps, now.time_s, model.loads(now));
  port.beat("done", options.steps);
  port.finish();
  model.finish(options.steps > 0 ? bus_s / static_cast<double>(options.steps) : 0.0);
  return 0;
}

}  // namespace flightsim::solver
