// SPDX-License-Identifier: MIT
#include "flight/rotor_commands.hpp"

#include "scenario/scenario.hpp"

namespace flightsim::solver {

std::vector<RotorCommand> hover_rotor_commands(const scenario::Aircraft& aircraft) {
  std::vector<RotorCommand> out;
  for (const scenario::RotorSpec& r : aircraft.rotors) out.push_back({.rpm = r.hover_rpm, .collective_rad = r.collective_rad});
  return out;
}

std::vector<DiskCommand> disk_commands(std::span<const RotorCommand> commands, const ReferenceScales& scales) {
  std::vector<DiskCommand> out;
  for (const RotorCommand& c : commands)
    out.push_back({.omega = scales.rate_to_nondim(rpm_to_rad_s(c.rpm)), .collective = c.collective_rad,
                   .cyclic_lateral = c.cyclic_lateral_rad, .cyclic_longitudinal = c.cyclic_longitudinal_rad,
                   .tilt = c.tilt_rad, .stopped = c.stopped});
  return out;
}

std::vector<DiskCommand> hover_commands(const scenario::Aircraft& aircraft, const ReferenceScales& scales) {
  return disk_commands(hover_rotor_commands(aircraft), scales);
}

}  // namespace flightsim::solver
