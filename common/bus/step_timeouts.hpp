// SPDX-License-Identifier: MIT
// How long a lock-step wait may take. Until the loop has gone round once (the first two steps:
// 0 and 1, or K and K + 1 of a flight resumed at K) every process may still be starting and
// discovering the others, so those waits get the startup timeout; after that a silent peer is
// reported after the peer timeout.
#pragma once

#include <chrono>
#include <cstdint>

namespace flightsim::bus {

struct StepTimeouts {
  std::chrono::milliseconds startup;
  std::chrono::milliseconds peer;
  std::int64_t first_step = 0;

  [[nodiscard]] std::chrono::milliseconds for_step(std::int64_t step) const noexcept {
    return step - first_step <= 1 ? startup : peer;
  }
};

[[nodiscard]] inline StepTimeouts step_timeouts(double startup_s, double peer_s, std::int64_t first_step = 0) {
  auto ms = [](double s) { return std::chrono::milliseconds(static_cast<std::int64_t>(s * 1000.0)); };
  return {ms(startup_s), ms(peer_s), first_step};
}

}  // namespace flightsim::bus
