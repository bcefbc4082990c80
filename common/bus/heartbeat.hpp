// SPDX-License-Identifier: MIT
// The status topic: who, host, pid, state, last step, step rate (best effort), at most a
// few times a second so that it costs nothing in the step loop.
#pragma once

#include <chrono>
#include <string>

#include <unistd.h>

#include "bus/writer.hpp"

namespace flightsim::bus {

class Heartbeat {
 public:
  explicit Heartbeat(Participant& participant) : writer_(participant) {
    char host[256] = {};
    gethostname(host, sizeof host - 1);
    status_.who(participant.options().who);
    status_.host(host);
    status_.pid(static_cast<std::int32_t>(getpid()));
    started_ = std::chrono::steady_clock::now();
  }

  // Publishes now when `state` changes, otherwise at most every 200 ms. The topic is best
  // effort: a sample DDS does not take (it happened once on a loaded machine, 2026-12-25, and
  // aborted a solver rank) is sent again at the next beat, never fatal.
  void beat(const std::string& state, std::int64_t last_step, const std::string& detail = {}) {
    const auto now = std::chrono::steady_clock::now();
    if (state == status_.state() && now - last_sent_ < std::chrono::milliseconds(200)) return;
    const double elapsed = std::chrono::duration<double>(now - started_).count();
    if (state == "running" && first_running_step_ < 0) {
      first_running_step_ = last_step;
      running_since_ = now;
    }
    const double running_s = std::chrono::duration<double>(now - running_since_).count();
    status_.state(state);
    status_.last_step(last_step);
    status_.steps_per_s(first_running_step_ >= 0 && running_s > 0 ? (last_step - first_running_step_) / running_s : 0.0);
    status_.detail(detail.empty() ? "up " + std::to_string(static_cast<int>(elapsed)) + " s" : detail);
    if (!writer_.try_write(status_)) return;  // last_sent_ unchanged: the next beat sends again
    last_sent_ = now;
  }

 private:
  Writer<msg::Status> writer_;
  msg::Status status_;
  std::chrono::steady_clock::time_point started_, last_sent_{}, running_since_{};
  std::int64_t first_running_step_ = -1;
};

}  // namespace flightsim::bus
