// SPDX-License-Identifier: MIT
#pragma once
// Stopping a run with a checkpoint, over the bus (issue 22; DESIGN §2). Anyone (the launcher on
// Ctrl-C or SIGTERM) asks with an event of kind "stop_request". dynamics_svc, which paces the
// steps, answers with an event "stop" naming the step K of the state it publishes next, and
// publishes state(K) only once every reader has acknowledged that event: whoever receives
// state(K) already knows the run stops there. Every process then saves its part of the
// checkpoint of step K and ends with status 0; `flightsim resume` goes on from it.
#include <chrono>
#include <cstdint>
#include <optional>
#include <string>

#include "bus/reader.hpp"
#include "bus/writer.hpp"

namespace flightsim::bus {

inline constexpr const char* stop_request_kind = "stop_request";
inline constexpr const char* stop_kind = "stop";

// The events a process needs to know about a stop; other events are passed over.
class StopListener {
 public:
  explicit StopListener(Participant& participant) : events_(participant) {}

  // Whether a stop has been asked for (dynamics_svc: then it announces one).
  [[nodiscard]] bool requested() {
    drain();
    return requested_;
  }
  // Whether the run stops at `step`: ask once state(step) has arrived.
  [[nodiscard]] bool stops_at(std::int64_t step) {
    drain();
    return stop_step_ && *stop_step_ == step;
  }
  // The step the run stops at, once announced.
  [[nodiscard]] std::optional<std::int64_t> stop_step() {
    drain();
    return stop_step_;
  }

 private:
  void drain() {
    while (auto e = events_.pop(std::chrono::milliseconds(0))) {
      if (e->kind() == stop_request_kind) requested_ = true;
      if (e->kind() == stop_kind) stop_step_ = e->step();
    }
  }

  Reader<msg::Event> events_;
  bool requested_ = false;
  std::optional<std::int64_t> stop_step_;
};

inline msg::Event stop_event(const std::string& kind, const std::string& source, std::int64_t step, double time_s,
                             const std::string& text) {
  msg::Event e;
  e.step(step);
  e.time_s(time_s);
  e.source(source);
  e.level(msg::EventLevel::INFO);
  e.kind(kind);
  e.text(text);
  return e;
}

// The launcher's request (step: the last it has seen, for the record).
inline void request_stop(Writer<msg::Event>& events, const std::string& source, std::int64_t step,
                         const std::string& why) {
  events.write(stop_event(stop_request_kind, source, step, 0.0, why));
}

// dynamics_svc: the run stops at `step`; returns once every reader has the event (or after
// `timeout`, false: a reader that has not acknowledged by then is gone or stuck).
inline bool announce_stop(Writer<msg::Event>& events, std::int64_t step, double time_s, std::chrono::milliseconds timeout) {
  events.write(stop_event(stop_kind, "dynamics_svc", step, time_s, "the run stops at this step, every process checkpointing it"));
  return events.wait_for_acknowledgments(timeout);
}

}  // namespace flightsim::bus
