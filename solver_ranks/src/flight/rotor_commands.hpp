// SPDX-License-Identifier: MIT
#pragma once
// Rotor commands from SI (rpm, rad) to the rotor models' solver units, and each rotor's
// command before the first arrives (its hover rpm and collective from the aircraft file).
#include "flight/flight_types.hpp"
#include "numerics/nondim.hpp"
#include "rotor/actuator_disk.hpp"

#include <span>
#include <vector>

namespace flightsim::scenario {
struct Aircraft;
}

namespace flightsim::solver {

[[nodiscard]] std::vector<RotorCommand> hover_rotor_commands(const scenario::Aircraft& aircraft);
[[nodiscard]] std::vector<DiskCommand> disk_commands(std::span<const RotorCommand> commands, const ReferenceScales& scales);
[[nodiscard]] std::vector<DiskCommand> hover_commands(const scenario::Aircraft& aircraft, const ReferenceScales& scales);

}  // namespace flightsim::solver
