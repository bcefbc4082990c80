// SPDX-License-Identifier: MIT
#include "rotor/actuator_disk_set.hpp"

#include <algorithm>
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
  sums_.clear();
  for (std::size_t i = 0; i < disks_.size(); ++i) disks_[i].tilt_to(cmds[i].tilt);  // nacelles, where they tilt
  for (ActuatorDisk& d : disks_) {
    d.sample(solver.conserved(), solver.gas());
    sums_.insert(sums_.end(), d.station_sums().begin(), d.station_sums().end());
  }
  if (solver.exchange()) solver.exchange()->sum(sums_);
  std::size_t at = 0;
  for (ActuatorDisk& d : disks_) {
    const std::span<double> s = d.station_sums();
    std::copy(sums_.begin() + static_cast<std::ptrdiff_t>(at), sums_.begin() + static_cast<std::ptrdiff_t>(at + s.size()),
              s.begin());
    at += s.size();
  }
  for (std::size_t i = 0; i < disks_.size(); ++i)
    loads_[i] = disks_[i].loads(cmds[i], solver.conserved(), solver.gas(), motion, sources_);
  if (apply) solver.set_sources(sources_);
  return loads_;
}

}  // namespace flightsim::solver
