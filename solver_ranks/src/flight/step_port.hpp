// SPDX-License-Identifier: MIT
#pragma once
// The flight driver's other side: where states and commands come from and loads go (DESIGN §2).
// The bus adapter (bridge/bus_step_port.hpp) is one; a captive schedule without a bus
// (flight/captive_port.hpp) is another. Waits end in a named timeout (the port's own), never hang.
#include "flight/flight_types.hpp"

#include <cstdint>
#include <span>
#include <string_view>
#include <vector>

namespace flightsim::solver {

class StepPort {
 public:
  virtual ~StepPort() = default;
  [[nodiscard]] virtual BodyState wait_state(std::int64_t step) = 0;
  // One command per aircraft rotor, in the aircraft file's order.
  [[nodiscard]] virtual std::vector<RotorCommand> wait_commands(std::int64_t step) = 0;
  virtual void publish_loads(std::int64_t step, double time_s, std::span<const PartLoad> parts) = 0;
  // Liveness: "waiting", "running", "computing", "failed", "done".
  virtual void beat(std::string_view state, std::int64_t step, std::string_view detail = {}) = 0;
  // Whether the run stops at this step (after its state, before its loads), every process saving
  // its checkpoint of it. Asked once state(step) has arrived; the same answer on every rank.
  [[nodiscard]] virtual bool stop_at(std::int64_t /*step*/) { return false; }
  // After the last step: what is still in flight is delivered.
  virtual void finish() {}
};

}  // namespace flightsim::solver
