// SPDX-License-Identifier: MIT
#pragma once
// Unit conversions written once.
#include <numbers>

namespace flightsim::solver {

inline constexpr double rpm_to_rad_s(double rpm) noexcept { return rpm * 2.0 * std::numbers::pi / 60.0; }

}  // namespace flightsim::solver
