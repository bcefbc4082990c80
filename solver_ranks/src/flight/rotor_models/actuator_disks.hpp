// SPDX-License-Identifier: MIT
#pragma once
// Actuator disks (issue 5): each rotor a disk of blade-element stations whose forces are
// sources in the cells its slab sweeps. The loads of a step are those of q^n under the last
// command; the command of the step then sets the sources for the step to n + 1.
#include "flight/rotor_model.hpp"
#include "rotor/actuator_disk_set.hpp"

#include <vector>

namespace flightsim::solver {

// Polars: the aircraft's `airfoil` beside its file (airfoils/NAME.csv), else the project's
// configs/airfoils. Throws PolarError naming the places looked at. Collective.
[[nodiscard]] ActuatorDiskSet make_actuator_disk_set(const scenario::Scenario& s, const ReferenceScales& scales,
                                                     const FlowSolver& solver);

class ActuatorDisks final : public RotorModel {
 public:
  // `hover`: each rotor's command before the first (its hover rpm and collective).
  ActuatorDisks(ActuatorDiskSet disks, FlowRun& run, const ReferenceScales& scales, std::vector<DiskCommand> hover);

  [[nodiscard]] std::string describe() const override;
  [[nodiscard]] RotorModelLoads loads(const BodyMotion& motion) override;
  void command(std::span<const DiskCommand> commands, const BodyMotion& motion, bool first) override;
  [[nodiscard]] InnerStats advance(double dt, const RigidPose& from, const RigidPose& to, double t_from, double t_to,
                                   const StepProgress& progress) override;
  void rotor_angles(std::span<double> angle, std::span<double> tilt) const override;
  void save_state(StateWriter& out) const override;
  void restore_state(StateReader& in) override;
  [[nodiscard]] bool rotor_scalars_per_rank() const override { return false; }
  [[nodiscard]] bool samples_inflow() const override { return true; }

 private:
  ActuatorDiskSet disks_;
  FlowRun& run_;
  ReferenceScales scales_;
  std::vector<DiskCommand> commands_;
  std::vector<double> angle_;  // integrated from the commanded rpm (rotor_loads.csv)
};

}  // namespace flightsim::solver
