// SPDX-License-Identifier: MIT
#pragma once
// A captive run's port, without a bus: the body held at rest at the origin, state n at time
// n dt; the rotor commands as last set (the same every step unless the caller trims them from
// the loads); the loads handed to the caller. flightsim_spin flies the flight driver through it.
#include "flight/step_port.hpp"

#include <functional>
#include <utility>

namespace flightsim::solver {

class CaptivePort final : public StepPort {
 public:
  using LoadsSink = std::function<void(std::int64_t step, double time_s, std::span<const PartLoad> parts)>;

  CaptivePort(double dt_s, std::vector<RotorCommand> commands, LoadsSink on_loads)
      : dt_s_(dt_s), commands_(std::move(commands)), on_loads_(std::move(on_loads)) {}

  [[nodiscard]] BodyState wait_state(std::int64_t step) override {
    return {.step = step, .time_s = static_cast<double>(step) * dt_s_};
  }
  [[nodiscard]] std::vector<RotorCommand> wait_commands(std::int64_t /*step*/) override { return commands_; }
  void publish_loads(std::int64_t step, double time_s, std::span<const PartLoad> parts) override {
    if (on_loads_) on_loads_(step, time_s, parts);
  }
  void beat(std::string_view, std::int64_t, std::string_view) override {}
  // The commands of the steps from the next on.
  void set_commands(std::vector<RotorCommand> commands) { commands_ = std::move(commands); }

 private:
  double dt_s_;
  std::vector<RotorCommand> commands_;
  LoadsSink on_loads_;
};

}  // namespace flightsim::solver
