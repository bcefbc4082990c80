// SPDX-License-Identifier: MIT
#pragma once
// The flight driver's port on the bus: state and rotor_cmd samples in, forces out, the
// heartbeat; conversions only (SolverBus holds the topics and their timeouts).
#include "bridge/solver_bus.hpp"
#include "flight/step_port.hpp"

namespace flightsim::solver {

class BusStepPort final : public StepPort {
 public:
  BusStepPort(SolverBus& bus, const scenario::Aircraft& aircraft) : bus_(bus), aircraft_(aircraft) {}

  [[nodiscard]] BodyState wait_state(std::int64_t step) override { return body_state_of(bus_.wait_state(step)); }
  [[nodiscard]] std::vector<RotorCommand> wait_commands(std::int64_t step) override {
    return rotor_commands_of(bus_.wait_rotor_cmd(step), aircraft_);
  }
  void publish_loads(std::int64_t step, double time_s, std::span<const PartLoad> parts) override {
    bus_.publish_forces(step, time_s, parts);
  }
  void beat(std::string_view state, std::int64_t step, std::string_view detail) override {
    bus_.beat(std::string(state), step, std::string(detail));
  }
  [[nodiscard]] bool stop_at(std::int64_t step) override { return bus_.stops_at(step); }
  void finish() override { bus_.flush(); }

 private:
  SolverBus& bus_;
  const scenario::Aircraft& aircraft_;
};

}  // namespace flightsim::solver
