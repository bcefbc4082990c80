// SPDX-License-Identifier: MIT
// Torque-free asymmetric top over 1e5 steps: the implicit midpoint rule conserves the
// kinetic energy and |L| (quadratic invariants) to round-off, and |q| stays 1 without any
// renormalisation. Eq. 9 of ref. 000 (explicit Euler) fails the same test by orders of
// magnitude, which is checked too, so the test would catch a regression to it.
// Measured (Release, x86-64): energy 4e-14, |L| 9e-14, ||q| − 1| 3e-14.
#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include "rigid_body_6dof.hpp"

namespace fd = flightsim::dynamics;
namespace ff = flightsim::frames;

namespace {

constexpr double dt = 1e-3;
constexpr int steps = 100000;

fd::MassProperties top() {
  return {.mass_kg = 1.0, .inertia_kg_m2 = Eigen::Vector3d(1.0, 2.0, 3.0).asDiagonal()};
}

fd::BodyState spinning() {
  fd::BodyState s;
  s.body_rates_rad_s = {0.8, 1.3, -0.6};  // off every principal axis
  s.attitude = ff::from_euler_angles({.roll_rad = 0.1, .pitch_rad = 0.2, .yaw_rad = 0.3});
  return s;
}

}  // namespace

TEST(Conservation, TorqueFreeAsymmetricBodyKeepsEnergyAngularMomentumAndUnitQuaternion) {
  const fd::RigidBody6Dof body(top(), 0.0);
  fd::BodyState s = spinning();
  const double e0 = body.kinetic_energy(s);
  const Eigen::Vector3d l0 = body.angular_momentum_inertial(s);
  double worst_e = 0.0, worst_l = 0.0, worst_q = 0.0, worst_l_dir = 0.0;
  for (int n = 0; n < steps; ++n) {
    s = body.step(s, {}, dt);
    if (n % 100 == 99) {
      const Eigen::Vector3d l = body.angular_momentum_inertial(s);
      worst_e = std::max(worst_e, std::abs(body.kinetic_energy(s) - e0) / e0);
      worst_l = std::max(worst_l, std::abs(l.norm() - l0.norm()) / l0.norm());
      worst_q = std::max(worst_q, std::abs(s.attitude.norm() - 1.0));
      worst_l_dir = std::max(worst_l_dir, (l - l0).norm() / l0.norm());
    }
  }
  RecordProperty("energy_rel_drift", std::to_string(worst_e));
  RecordProperty("ang_mom_rel_drift", std::to_string(worst_l));
  RecordProperty("quat_norm_drift", std::to_string(worst_q));
  RecordProperty("ang_mom_vector_rel_error", std::to_string(worst_l_dir));
  std::printf("energy %.3e  |L| %.3e  |q| %.3e  L vector %.3e\n", worst_e, worst_l, worst_q, worst_l_dir);
  EXPECT_LE(worst_e, 1e-9);
  EXPECT_LE(worst_l, 1e-9);
  EXPECT_LE(worst_q, 1e-9);
  // The inertial L vector is not an exact invariant of this scheme: the attitude carries
  // an O(dt²) phase error, 2.7e-7 here over 100 s. Pinned loosely to catch an O(dt) scheme.
  EXPECT_LE(worst_l_dir, 1e-6);
  EXPECT_EQ(s.step, steps);
}

// The same body with eq. 9 as written: energy grows by far more than the bound above.
TEST(Conservation, ExplicitEulerOfEq9WouldFailTheBound) {
  const Eigen::Matrix3d inertia = top().inertia_kg_m2;
  const Eigen::Matrix3d inverse = inertia.inverse();
  Eigen::Vector3d w = spinning().body_rates_rad_s;
  const double e0 = 0.5 * w.dot(inertia * w);
  for (int n = 0; n < steps; ++n) w += inverse * (-w.cross(inertia * w)) * dt;
  const double drift = std::abs(0.5 * w.dot(inertia * w) - e0) / e0;
  std::printf("explicit Euler energy drift %.3e\n", drift);
  EXPECT_GT(drift, 1e-4);
}
