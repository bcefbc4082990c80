// SPDX-License-Identifier: MIT
#include "viewer_svc/node/live_source.hpp"

#include <algorithm>
#include <chrono>
#include <optional>
#include <thread>

#include <spdlog/spdlog.h>

#include "bus/heartbeat.hpp"
#include "bus/reader.hpp"
#include "bus/run_stop.hpp"
#include "util/stop_flag.hpp"

namespace flightsim::viewer {

int run_live(ViewerPipeline& pipeline, const LiveOptions& options) {
  using clock = std::chrono::steady_clock;
  using std::chrono::milliseconds;
  bus::Participant participant({options.domain_id, options.run_id, "viewer_svc"});
  bus::Reader<msg::RunInfo> run_info(participant);
  bus::Reader<msg::SurfaceMesh> surface(participant);
  bus::Reader<msg::State> state(participant);
  bus::Reader<msg::RotorCmd> rotor_cmd(participant);
  bus::Reader<msg::FieldSlice> field(participant);
  bus::Heartbeat heartbeat(participant);
  bus::StopListener stop(participant);
  const auto started = clock::now();
  auto last_sample = started;
  heartbeat.beat("waiting", -1, "for run_info");
  for (;;) {
    if (util::stop_requested()) {
      pipeline.finish();
      spdlog::warn("viewer: stopped by signal {}; video closed after {} frames", util::stop_signal(), pipeline.stats().frames_rendered);
      return 130;
    }
    bool any = false;
    while (auto m = run_info.pop(milliseconds(0))) pipeline.on_run_info(*m), any = true;
    while (auto m = surface.pop(milliseconds(0))) pipeline.on_surface_mesh(*m), any = true;
    while (auto m = rotor_cmd.pop(milliseconds(0))) pipeline.on_rotor_cmd(*m), any = true;
    while (auto m = state.pop(milliseconds(0))) pipeline.on_state(*m), any = true;
    while (auto m = field.pop(milliseconds(0))) pipeline.on_field_slice(*m), any = true;
    const auto now = clock::now();
    if (any) {
      last_sample = now;
      pipeline.pump();
      heartbeat.beat("running", pipeline.stats().last_step,
                     "drawn " + std::to_string(pipeline.stats().frames_rendered) + ", dropped " + std::to_string(pipeline.stats().frames_dropped));
      continue;
    }
    const double quiet_s = std::chrono::duration<double>(now - last_sample).count();
    // The last step's state is in (the run's last, or the one it stops at with a checkpoint,
    // bus/run_stop.hpp): wait for its fields a moment (they come after it), then end.
    const std::optional<std::int64_t> stop_step = stop.stop_step();
    const std::int64_t last = stop_step ? std::min(*stop_step, pipeline.run_steps()) : pipeline.run_steps();
    if (pipeline.have_run_info() && pipeline.last_state_step() >= last && quiet_s > 0.5) {
      pipeline.finish();
      spdlog::info("viewer: run {} at step {}; {} frames drawn, {} dropped, {:.0f} ms per frame",
                   last < pipeline.run_steps() ? "stopped" : "complete", pipeline.last_state_step(),
                   pipeline.stats().frames_rendered, pipeline.stats().frames_dropped, pipeline.stats().mean_frame_ms);
      heartbeat.beat("done", pipeline.last_state_step());
      return 0;
    }
    if (!pipeline.have_run_info() && quiet_s > options.startup_timeout_s && last_sample == started) {
      pipeline.finish();
      spdlog::error("viewer: timed out after {:.0f} s waiting for run_info from solver_rank_0 (nothing arrived on run/{})",
                    options.startup_timeout_s, options.run_id);
      return 1;
    }
    if (last_sample != started && quiet_s > options.idle_timeout_s) {
      pipeline.finish();
      spdlog::warn("viewer: no samples for {:.0f} s, the run seems over; video closed after {} frames", quiet_s,
                   pipeline.stats().frames_rendered);
      return 0;
    }
    heartbeat.beat(pipeline.have_run_info() ? "running" : "waiting", pipeline.stats().last_step);
    std::this_thread::sleep_for(milliseconds(5));
  }
}

}  // namespace flightsim::viewer
