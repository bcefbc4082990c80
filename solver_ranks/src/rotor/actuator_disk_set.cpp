// SPDX-License-Identifier: MIT
#include "rotor/actuator_disk_set.hpp"

#include <stdexcept>

namespace flightsim::solver {

ActuatorDiskSet::ActuatorDiskSet(const std::vector<DiskRotor>& rotors, std::vector<std::unique_ptr<AirfoilPolar>> polars,
                                 const DiskDiscretisation& d, const FlowSolver& solver)
    : polars_(std::move(polars)), loads_(rotors.size()) {
  disks_.reserve(rotors.size());
  for (const DiskRotor& r : rotors) disks_.emplace_back(r, d, solver.mesh(), solver.exchange());
}

std::span<const RotorLoad> ActuatorDiskSet::evaluate(std::span<const DiskCommand> cmds, const BodyMotion& motion,
                                                     FlowSolver& solver, bool apply) {
  if (cmds.size() != disks_.size())
    throw std::invalid_argument("actuator disks: " + std::to_string(cmds.size()) + " commands for " +
                                std::to_string(disks_.size()) + " rotors");
  sources_.clear();
  for (std::size_t i = 0; i < disks_.size(); ++i)
    loads_[i] = disks_[i].evaluate(cmds[i], solver.conserved(), solver.gas(), motion, sources_);
  if (apply) solver.set_sources(sources_);
  return loads_;
}

}  // namespace flightsim::solver
