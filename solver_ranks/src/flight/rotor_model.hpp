// SPDX-License-Identifier: MIT
#pragma once
// The rotor-model seam of a flight on the Euler solver: how the aircraft's rotors act on the
// flow and what the walls and rotors carry back. Implementations: actuator disks (sources in
// the cells they sweep), resolved rotors (meshed blades in zones behind sliding interfaces) and
// the body alone (no rotor modelled in the flow). A new model is one file in rotor_models/ and
// one line in rotor_model_registry.cpp. All in solver units; collective over the ranks.
#include "assembly/wall_forces.hpp"
#include "flight/flight_model.hpp"
#include "flight/model_state.hpp"
#include "rotor/actuator_disk.hpp"
#include "run/flow_run.hpp"

#include <memory>
#include <span>
#include <string>
#include <vector>

namespace flightsim::scenario {
struct Scenario;
}

namespace flightsim::solver {

// This rank's part of the current flow's loads.
struct RotorModelLoads {
  std::span<const PatchForce> walls;  // per mesh patch
  std::vector<RotorLoad> rotors;      // per aircraft rotor; empty when no rotor is modelled
};

class RotorModel {
 public:
  virtual ~RotorModel() = default;
  // One log line: the model and its discretisation.
  [[nodiscard]] virtual std::string describe() const = 0;
  [[nodiscard]] virtual RotorModelLoads loads(const BodyMotion& motion) = 0;
  // The commands for the step from `motion` (first: the run's first, before any step).
  virtual void command(std::span<const DiskCommand> commands, const BodyMotion& motion, bool first) = 0;
  // The flow from `from` at t_from to `to` at t_to = t_from + dt. Throws RunFailure.
  [[nodiscard]] virtual InnerStats advance(double dt, const RigidPose& from, const RigidPose& to, double t_from,
                                           double t_to, const StepProgress& progress) = 0;
  // For rotor_loads.csv: each rotor's angle turned and its nacelle's tilt (rad).
  virtual void rotor_angles(std::span<double> angle, std::span<double> tilt) const = 0;
  // Per wall patch: the rotor it belongs to (its loads are in the rotor's), -1 for the body's.
  [[nodiscard]] virtual std::span<const int> patch_rotor() const { return {}; }
  // A rotor's thrust and torque: this rank's part (true) or already the whole rotor's.
  [[nodiscard]] virtual bool rotor_scalars_per_rank() const = 0;
  // Whether RotorLoad::mean_inflow is sampled (rotor_loads.csv's inflow columns).
  [[nodiscard]] virtual bool samples_inflow() const { return false; }
  // For a checkpoint at a step boundary (after advance): what the model carries from step to
  // step besides the flow and its zones' poses (angles turned, the last commands). restore_state
  // puts it back into a model freshly made for the restored flow, so the flight goes on bit for bit.
  virtual void save_state(StateWriter& out) const = 0;
  virtual void restore_state(StateReader& in) = 0;
};

// What a rotor model is built from: the scenario, the flow and the body's first pose.
struct RotorModelContext {
  const scenario::Scenario& scenario;
  const ReferenceScales& scales;
  FlowRun& run;
  const RigidPose& body;
};

// The scenario's solver.rotor_model (the body alone when the aircraft has no rotors). Collective.
[[nodiscard]] std::unique_ptr<RotorModel> make_rotor_model(const RotorModelContext& context);

}  // namespace flightsim::solver
