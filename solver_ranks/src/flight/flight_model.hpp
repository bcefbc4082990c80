// SPDX-License-Identifier: MIT
#pragma once
// What the flight driver steps: the flow solver with its rotor model (flight/flow_flight.hpp)
// or the fixture's known loads (fixture/known_loads_flight.hpp). The driver owns the order of
// the calls (DESIGN §2); a model owns what each call computes.
#include "flight/flight_types.hpp"

#include <cstdint>
#include <functional>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

namespace flightsim::solver {

// A step that cannot be computed (the flow broke down): the driver reports it and the process
// exits 3. The flow solver's RunFailure is translated into it by its model.
class StepFailure : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct StepReport {
  int inner_iterations = 0;
  double residual_first = 0.0, residual_last = 0.0;
};

// progress(k, m): part k of m of a long step is done (the port says "computing" with it).
using StepProgress = std::function<void(int, int)>;

class FlightModel {
 public:
  virtual ~FlightModel() = default;
  // The body as the first state has it, before any load.
  virtual void start(const BodyState& first) = 0;
  // Instead of start(): the flight goes on from its checkpoint of step `at.step` (the state it
  // reached). Throws CheckpointError when there is none or it does not fit this flight.
  virtual void resume(const BodyState& at) = 0;
  // The loads of the current step's flow (step `now.step`), this rank's share per part.
  [[nodiscard]] virtual std::vector<PartLoad> loads(const BodyState& now) = 0;
  // After the loads are out: what else is taken from this step's flow (field lattices).
  virtual void observe(const BodyState& /*now*/) {}
  // The command of step `now.step`: it holds over the step to the next state.
  virtual void command(const BodyState& now, std::span<const RotorCommand> commands) = 0;
  // From `now` to `next`. Throws StepFailure.
  [[nodiscard]] virtual StepReport advance(const BodyState& now, const BodyState& next, const StepProgress& progress) = 0;
  // After a step has reached `now`: output on its cadence (VTU).
  virtual void stepped(const BodyState& /*now*/) {}
  // This rank's part of the run's checkpoint of step `now.step` (resume() reads it back).
  virtual void checkpoint(const BodyState& now) = 0;
  // After the last step; bus_wait_s_per_step is the driver's own measure.
  virtual void finish(double /*bus_wait_s_per_step*/) {}
};

}  // namespace flightsim::solver
