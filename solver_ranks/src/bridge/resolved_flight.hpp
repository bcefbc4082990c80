// SPDX-License-Identifier: MIT
#pragma once
// Resolved rotors in a flight on the bus (issue 4): the aircraft's rotors as zones turning
// behind sliding interfaces. A flight step (time.dt_s) is cut into solver substeps so that the
// blades move a few degrees per substep (solver.resolved); over the substeps the body's pose
// goes from state(n) to state(n + 1) and each rotor turns at its commanded signed rpm. The
// forces of step n + 1 are the mean of the walls' loads over the substeps (blade passage runs
// faster than the flight step samples); each rotor's walls report as one part named after it.
// A rotor with a nacelle (aircraft file `tilt`) turns inside its tilt zone, which follows the
// commanded tilt_rad; its thrust is reported along its tilted axis.
#include "assembly/wall_forces.hpp"
#include "motion/spinning_rotors.hpp"
#include "numerics/nondim.hpp"
#include "rotor/actuator_disk.hpp"
#include "rotor/resolved_rotor_loads.hpp"
#include "run/flow_run.hpp"
#include "scenario/scenario.hpp"

#include <functional>
#include <span>
#include <vector>

namespace flightsim::solver {

// Substeps per flight step: solver.resolved.substeps, or enough that the fastest rotor at 1.25
// times its hover rpm turns at most turn_per_substep_deg in one.
[[nodiscard]] int resolved_substeps(const scenario::Scenario& s);

class ResolvedFlight {
 public:
  // Couples the interfaces and places the zones with the body at `body`. Collective.
  ResolvedFlight(const scenario::Scenario& s, const ReferenceScales& scales, FlowRun& run, const RigidPose& body);

  // Puts the nacelles at `tilt` (rad per rotor) with the body at `body`, without motion: the
  // first command's tilt, before the first step. Collective.
  void place_nacelles(std::span<const double> tilt, const RigidPose& body);

  // From `from` at t to `to` at t + dt, each rotor turning at omega[i] (rad per solver time
  // unit, its own spin way) and each nacelle moving to tilt[i] (rad) at a constant rate. Sums
  // the inner iterations; RunFailure as FlowRun::advance. progress(k, m) after substep k of m
  // (the bus says "computing" with it).
  InnerStats advance(double dt, const RigidPose& from, const RigidPose& to, double t, std::span<const double> omega,
                     std::span<const double> tilt, const std::function<void(int, int)>& progress = {});

  // The walls' loads for the forces topic: after advance, the mean over its substeps; before,
  // those of the current state (collective then). Per rank (partial sums).
  [[nodiscard]] std::span<const PatchForce> patch_forces();
  // Each rotor's load from the last patch_forces(): this rank's part (scalars included).
  [[nodiscard]] std::vector<RotorLoad> rotor_loads() const;
  // Per patch: the rotor it belongs to (its index in the aircraft), -1 for the body's.
  [[nodiscard]] std::span<const int> patch_rotor() const noexcept { return patch_rotor_; }
  [[nodiscard]] int substeps() const noexcept { return substeps_; }
  [[nodiscard]] const SpinningRotors& rotors() const noexcept { return spinning_; }

 private:
  FlowRun& run_;
  std::vector<ResolvedRotor> rotors_;
  std::vector<RotorTurn> turns_;
  SpinningRotors spinning_;
  int substeps_;
  std::vector<int> patch_rotor_;
  std::vector<PatchForce> mean_;
  bool have_mean_ = false;
};

}  // namespace flightsim::solver
