// SPDX-License-Identifier: MIT
#pragma once
// All actuator disks of an aircraft: one evaluation gives every rotor's load and the sources
// of all of them (set into the flow solver for the next step, or only reported).
#include "rotor/actuator_disk.hpp"
#include "time/flow_solver.hpp"

#include <memory>
#include <span>
#include <vector>

namespace flightsim::solver {

class ActuatorDiskSet {
 public:
  // `polars` own the tables the rotors point to. Collective (each disk finds its cells).
  ActuatorDiskSet(const std::vector<DiskRotor>& rotors, std::vector<std::unique_ptr<AirfoilPolar>> polars,
                  const DiskDiscretisation& d, const FlowSolver& solver);

  // Loads of every rotor (this rank's part) from the solver's current state, each disk at its
  // command's nacelle tilt; with `apply`, the sources become the solver's for the next step.
  // cmds in rotor order. Collective.
  std::span<const RotorLoad> evaluate(std::span<const DiskCommand> cmds, const BodyMotion& motion, FlowSolver& solver,
                                      bool apply);

  [[nodiscard]] const std::vector<ActuatorDisk>& disks() const noexcept { return disks_; }

 private:
  std::vector<std::unique_ptr<AirfoilPolar>> polars_;
  std::vector<ActuatorDisk> disks_;
  std::vector<RotorLoad> loads_;
  std::vector<CellSource> sources_;
  std::vector<double> sums_;  // every disk's station sums: one reduction per evaluation
};

}  // namespace flightsim::solver
