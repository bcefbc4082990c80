// SPDX-License-Identifier: MIT
#include "open_loop_law.hpp"

#include <algorithm>

namespace flightsim::control {

double limit_rpm(double rpm, const scenario::ControlConfig& c) noexcept {
  return c.rpm_limited ? std::clamp(rpm, c.rpm_min, c.rpm_max) : rpm;
}

std::vector<RotorSetpoint> open_loop_setpoints(const scenario::Aircraft& aircraft, const scenario::ControlConfig& c) {
  std::vector<RotorSetpoint> out;
  out.reserve(aircraft.rotors.size());
  for (const auto& rotor : aircraft.rotors) {
    RotorSetpoint sp;
    sp.rotor = rotor.name;
    const auto it = c.open_loop.rpm_per_rotor.find(rotor.name);
    sp.rpm = limit_rpm(it != c.open_loop.rpm_per_rotor.end() ? it->second : c.open_loop.rpm, c);
    sp.collective_rad = rotor.collective_rad;
    if (rotor.tilt) sp.tilt_rad = c.open_loop.tilt_rad;  // a fixed rotor has no nacelle to tilt
    out.push_back(sp);
  }
  return out;
}

}  // namespace flightsim::control
