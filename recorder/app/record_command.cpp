// SPDX-License-Identifier: MIT
#include "record_command.hpp"

#include <chrono>
#include <thread>

#include <spdlog/spdlog.h>

#include "bus/heartbeat.hpp"
#include "util/stop_flag.hpp"

namespace flightsim::recorder {
using Clock = std::chrono::steady_clock;

int record_command(const RecordOptions& options, double duration_s) {
  const auto started = Clock::now();
  BusRecorder recorder(options);
  bus::Heartbeat heartbeat(recorder.status_participant());
  spdlog::info("recording partition '{}' of domain {} to {}", options.partition, options.domain_id,
               options.out.string());
  // Status is best effort and volatile: keep saying it, a launcher that joins late still hears.
  while (!util::stop_requested()) {
    const auto written = static_cast<std::int64_t>(recorder.messages_written());
    heartbeat.beat(written == 0 ? "ready" : "recording", written);
    if (duration_s > 0 && std::chrono::duration<double>(Clock::now() - started).count() >= duration_s) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  // A signal that every process of the run got (a cluster's time limit): the run stops at its
  // next step with a checkpoint, and the recording must reach it. Record on while the flight's
  // pacer is there (a second signal, or a minute, ends it), and a moment longer for the samples
  // of its last step still on their way from the other writers.
  if (util::stop_requested() && recorder.flight_running()) {
    spdlog::info("signal {}: recording until the run has stopped", util::stop_signal());
    util::stop_with_checkpoint_first(std::chrono::seconds(60));
    while (recorder.flight_running() && !util::stop_now()) std::this_thread::sleep_for(std::chrono::milliseconds(50));
    if (!util::stop_now()) std::this_thread::sleep_for(std::chrono::milliseconds(500));
  }
  heartbeat.beat("stopping", static_cast<std::int64_t>(recorder.messages_written()));
  recorder.stop();
  std::uint64_t missing = 0;
  for (const auto& [topic, t] : recorder.tally()) {
    spdlog::info("{}: {} messages from {} writers, {:.3f} MB{}", topic, t.messages, t.writers, t.bytes / 1e6,
                 t.missing ? ", " + std::to_string(t.missing) + " MISSING" : "");
    missing += t.missing;
  }
  spdlog::info("closed {}: {} messages", options.out.string(), recorder.messages_written());
  if (missing > 0) spdlog::warn("{} messages announced by writers' sequence numbers never arrived", missing);
  return 0;
}

}  // namespace flightsim::recorder
