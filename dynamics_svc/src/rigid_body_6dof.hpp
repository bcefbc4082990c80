// SPDX-License-Identifier: MIT
// The 6-DOF rigid body of the references (000 eqs. 5–9): m d²r/dt² = F, I dω/dt + ω × Iω = T.
// One include for the whole domain API of dynamics_svc.
//
// Translation (inertial axes), exactly eqs. 7–8, exact for a constant force:
//   v^{n+1} = v^n + (F^n/m + g) dt,  r^{n+1} = r^n + ½ (v^{n+1} + v^n) dt,  g = (0, −g, 0).
// Rotation (body axes) deliberately differs from eq. 9. Eq. 9 is explicit Euler: it pumps
// energy and |L| into a torque-free body at O(dt) per unit time, so a long hover drifts in
// attitude rate. We use the implicit midpoint rule on eq. 6 (rotation_step.hpp), which
// conserves both quadratic invariants (ω·Iω and |Iω|) of the torque-free body exactly up
// to round-off, is second order, and reduces to eq. 9 with its gyroscopic term dropped,
// ω^{n+1} = ω^n + I^{-1} T dt, whenever ω × Iω = 0 (e.g. spin about a principal axis).
// Attitude: q^{n+1} = q^n ⊗ exp(ω^{n+1/2} dt), exact for a constant body rate and for a rate
// growing linearly about a fixed principal axis. |q| = 1 by construction (product of unit
// quaternions); nothing is renormalised, so round-off drift of |q| stays visible.
//
// Constraints (DofConstraints): translations are independent. For rotations the imposed
// axes are BODY axes, and a constraint moment about each imposed axis absorbs the rest of
// Euler's equation on that axis; the free axes obey their rows of eq. 6 with the imposed
// rates inside the gyroscopic and inertia-coupling terms. "Fixed" about one body axis means
// the step's rotation vector has no component on that axis: with all three rotations
// fixed the attitude is held bit for bit, and with only one free axis the body turns about
// that (then inertially fixed) axis. With two free axes (e.g. x fixed, y and z free) the
// per-step rotations about y and z do not commute, so the attitude can still acquire a
// rotation about the body x direction at second order (like parking a car); roll about
// x is held per step, not as an Euler angle. A DOF switched to fixed while moving stops at
// once (impulsive constraint), and its reported acceleration is (0 − rate^n)/dt.
#pragma once

#include <span>

#include <Eigen/Core>

#include "body_state.hpp"
#include "dof_constraints.hpp"
#include "frames/euler_angles.hpp"
#include "wrench_sum.hpp"

namespace flightsim::dynamics {

class RigidBody6Dof {
 public:
  // Throws std::invalid_argument unless mass > 0 and the inertia is symmetric positive
  // definite, and gravity is finite. Gravity acts along inertial −y (y up).
  RigidBody6Dof(const MassProperties& body, double gravity_m_s2);

  // Advances s by dt under the aerodynamic wrench w (gravity added here): step + 1,
  // time + dt. Throws std::invalid_argument for dt ≤ 0, a non-finite input or an attitude
  // with ||q| − 1| > attitude_norm_tolerance; std::runtime_error if the rotation solve
  // fails to converge.
  [[nodiscard]] BodyState step(const BodyState& s, const Wrench& w, double dt_s,
                               const DofConstraints& c = {}) const;

  [[nodiscard]] const MassProperties& mass_properties() const noexcept { return body_; }
  [[nodiscard]] const Eigen::Vector3d& gravity_m_s2() const noexcept { return gravity_; }

  // Inertial angular momentum R(q) I ω (kg m²/s) and kinetic energy (J) of a state.
  [[nodiscard]] Eigen::Vector3d angular_momentum_inertial(const BodyState& s) const;
  [[nodiscard]] double kinetic_energy(const BodyState& s) const;

  // Round-off drift of |q| over ~1e8 steps is far below this; beyond it the input state is
  // corrupt and is rejected rather than silently renormalised.
  static constexpr double attitude_norm_tolerance = 1e-6;

 private:
  MassProperties body_;
  Eigen::Vector3d gravity_;
};

}  // namespace flightsim::dynamics
