// SPDX-License-Identifier: MIT
#pragma once
// Resolved rotors (issue 4): the aircraft's rotors as zones turning behind sliding interfaces.
// A flight step is cut into solver substeps so that the blades move a few degrees per substep
// (solver.resolved); over the substeps the body's pose goes from one state to the next and each
// rotor turns at its commanded signed rpm. The loads are the mean of the walls' over the
// substeps (blade passage runs faster than the flight step samples); each rotor's walls report
// as one part named after it. A rotor with a nacelle (aircraft file `tilt`) turns inside its
// tilt zone, which follows the commanded tilt; its thrust is reported along its tilted axis.
// Blades meshed in pitch zones (pitch_<R>_<k>) turn by the command's collective and cyclic at
// their azimuth every substep (motion/spinning_rotors.hpp), unless blade_pitch is off: then
// they hold their meshed pitch.
#include "flight/rotor_model.hpp"
#include "motion/spinning_rotors.hpp"
#include "rotor/resolved_rotor_loads.hpp"

#include <vector>

namespace flightsim::solver {

struct ResolvedRotorSetup {
  std::vector<RotorTurn> rotors{};  // per aircraft rotor, solver units (rpm unused: the commands turn them)
  int substeps = 1;               // solver substeps per flight step
  bool conservative = false;      // fluxes per overlap piece instead of eq. (4) ghost states
  bool blade_pitch = false;       // the blades follow the commanded pitch (each rotor needs pitch zones)
  // Rotors whose aircraft file gives a gimballed hub: resolved blades do not flap, so their
  // cyclic pitches rigid blades (a hub moment, where the actuator disk tilts the tip-path plane).
  std::vector<std::string> gimballed{};
};

// Substeps per flight step: solver.resolved.substeps, or enough that the fastest rotor at 1.25
// times its hover rpm turns at most turn_per_substep_deg in one.
[[nodiscard]] int resolved_substeps(const scenario::Scenario& s);
[[nodiscard]] ResolvedRotorSetup resolved_rotor_setup(const scenario::Scenario& s, const ReferenceScales& scales);

class ResolvedRotors final : public RotorModel {
 public:
  // Couples the interfaces and places the zones with the body at `body`. Collective.
  ResolvedRotors(ResolvedRotorSetup setup, FlowRun& run, const RigidPose& body);

  [[nodiscard]] std::string describe() const override;
  [[nodiscard]] RotorModelLoads loads(const BodyMotion& motion) override;
  void command(std::span<const DiskCommand> commands, const BodyMotion& motion, bool first) override;
  [[nodiscard]] InnerStats advance(double dt, const RigidPose& from, const RigidPose& to, double t_from, double t_to,
                                   const StepProgress& progress) override;
  void rotor_angles(std::span<double> angle, std::span<double> tilt) const override;
  [[nodiscard]] std::span<const int> patch_rotor() const override { return patch_rotor_; }
  void save_state(StateWriter& out) const override;
  void restore_state(StateReader& in) override;
  [[nodiscard]] bool rotor_scalars_per_rank() const override { return true; }

 private:
  // Each rotor's load from mean_ (this rank's part), thrust along its axis as its nacelle holds it now.
  [[nodiscard]] std::vector<RotorLoad> rotor_loads() const;

  FlowRun& run_;
  ResolvedRotorSetup setup_;
  std::vector<ResolvedRotor> rotors_;
  SpinningRotors spinning_;
  std::vector<int> patch_rotor_;
  std::vector<PatchForce> mean_;
  bool have_mean_ = false;
  std::vector<double> omega_, tilt_;  // the last command's
  std::vector<SpinningRotors::PitchCommand> pitch_;
};

}  // namespace flightsim::solver
