// SPDX-License-Identifier: MIT
#pragma once
// From the scenario and the bus samples to the actuator disks' inputs, in solver units:
// rotor geometry (aircraft file), commands (rotor_cmd), the body's motion (state).
#include "numerics/nondim.hpp"
#include "rotor/actuator_disk_set.hpp"
#include "scenario/scenario.hpp"

#include "flightsim/msg/RotorCmd.h"
#include "flightsim/msg/State.h"

#include <span>
#include <vector>

namespace flightsim::solver {

// Polars: the aircraft's `airfoil` beside its file (airfoils/NAME.csv), else the project's
// configs/airfoils. Throws PolarError naming the places looked at. Collective.
[[nodiscard]] ActuatorDiskSet make_actuator_disks(const scenario::Scenario& s, const ReferenceScales& scales,
                                                  const FlowSolver& solver);

// One command per aircraft rotor, matched by name; without a sample (before the first
// rotor_cmd) every rotor turns at its hover rpm and collective.
void disk_commands(const msg::RotorCmd* cmd, const scenario::Aircraft& aircraft, const ReferenceScales& scales,
                   std::vector<DiskCommand>& out);

[[nodiscard]] BodyMotion body_motion(const msg::State& s, const RigidPose& pose, const ReferenceScales& scales);

// Each rotor's whole load from this rank's parts (collective): force, moment and in-plane force
// summed over the ranks, and thrust and torque too when they are per rank (resolved rotors;
// an actuator disk's are already the whole rotor's).
[[nodiscard]] std::vector<RotorLoad> summed_over_ranks(std::span<const RotorLoad> loads, Exchange* exchange,
                                                       bool scalars_per_rank);

}  // namespace flightsim::solver
