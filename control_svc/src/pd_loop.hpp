// SPDX-License-Identifier: MIT
// One PD loop with an optional integral: u = kp e + ki ∫e dt − kd ẏ, the derivative taken on
// the measurement's rate (ẏ) so that a target step does not kick the output. Where the
// output is clamped by its user, step_within stops the integral from winding up.
#pragma once

#include "scenario/scenario.hpp"
#include "util/state_values.hpp"

namespace flightsim::control {

class PdLoop {
 public:
  explicit PdLoop(const scenario::PdGains& gains = {}) : gains_(gains) {}

  // e: target − measured; rate: d(measured)/dt − d(target)/dt.
  [[nodiscard]] double step(double error, double rate, double dt_s) noexcept {
    integral_ += error * dt_s;
    return gains_.kp * error + gains_.ki * integral_ - gains_.kd * rate;
  }
  // As step, for an output the caller clamps to [lo, hi]: while the output lies beyond a
  // limit and the error pushes it further out, the integral holds (conditional integration),
  // so that leaving the limit does not first unwind what was summed there.
  [[nodiscard]] double step_within(double error, double rate, double dt_s, double lo, double hi) noexcept {
    const double u = gains_.kp * error + gains_.ki * (integral_ + error * dt_s) - gains_.kd * rate;
    const bool winding = (u > hi && error > 0.0) || (u < lo && error < 0.0);
    if (!winding) integral_ += error * dt_s;
    return gains_.kp * error + gains_.ki * integral_ - gains_.kd * rate;
  }
  void reset() noexcept { integral_ = 0.0; }
  // The integral, for a checkpoint.
  void save_state(util::StateWriter& out) const { out.put(integral_); }
  void restore_state(util::StateReader& in) { integral_ = in.next(); }

 private:
  scenario::PdGains gains_;
  double integral_ = 0.0;
};

}  // namespace flightsim::control
