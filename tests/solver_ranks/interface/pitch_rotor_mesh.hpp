// SPDX-License-Identifier: MIT
#pragma once
// The blade-pitch tests' mesh: one 3-blade rotor alone in a small far field, each blade in its
// own pitch zone (meshgen, resolved blades, test sizes: about 2 s, some 40 k cells).
#include "assembly/sliding_interface.hpp"
#include "motion/spinning_rotors.hpp"

#include <scenario/scenario.hpp>

#include <filesystem>
#include <vector>

namespace flightsim::solver::testing {

// Rotor T: hub off the origin, thrust axis up, spin -1 (so that a sign slip in the spin shows).
[[nodiscard]] scenario::RotorSpec pitch_rotor();
void write_pitch_rotor_mesh(const std::filesystem::path& file);
// Rotor T for SpinningRotors, its blades pitching; the four interfaces' axes.
[[nodiscard]] std::vector<RotorTurn> pitch_rotor_turns();
[[nodiscard]] std::vector<InterfaceAxis> pitch_rotor_axes();

}  // namespace flightsim::solver::testing
