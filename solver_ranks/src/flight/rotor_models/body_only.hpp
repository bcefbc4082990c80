// SPDX-License-Identifier: MIT
#pragma once
// No rotor in the flow: the body's walls alone (an aircraft without rotors, or a glider).
#include "flight/rotor_model.hpp"

namespace flightsim::solver {

class BodyOnly final : public RotorModel {
 public:
  explicit BodyOnly(FlowRun& run) : run_(run) {}

  [[nodiscard]] std::string describe() const override { return "no rotors in the flow: the body's walls alone"; }
  [[nodiscard]] RotorModelLoads loads(const BodyMotion& motion) override {
    return {run_.solver().wall_forces(motion.pose.translation), {}};
  }
  void command(std::span<const DiskCommand>, const BodyMotion&, bool) override {}
  [[nodiscard]] InnerStats advance(double dt, const RigidPose&, const RigidPose& to, double, double t_to,
                                   const StepProgress&) override {
    return run_.advance(dt, to, t_to);
  }
  void rotor_angles(std::span<double>, std::span<double>) const override {}
  void save_state(StateWriter&) const override {}
  void restore_state(StateReader&) override {}
  [[nodiscard]] bool rotor_scalars_per_rank() const override { return false; }

 private:
  FlowRun& run_;
};

}  // namespace flightsim::solver
