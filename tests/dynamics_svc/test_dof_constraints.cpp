// SPDX-License-Identifier: MIT
// Fixed DOFs do not move at all (bitwise); prescribed DOFs move at exactly the given rate;
// the accelerations reported for imposed DOFs follow from the imposed motion.
#include <cmath>

#include <gtest/gtest.h>

#include "rigid_body_6dof.hpp"

namespace fd = flightsim::dynamics;
namespace ff = flightsim::frames;
using fd::DofMode;

namespace {

// A full inertia tensor (products of inertia), so that every axis couples to every other.
fd::MassProperties coupled_body() {
  Eigen::Matrix3d inertia;
  inertia << 3.0, 0.2, -0.1, 0.2, 4.0, 0.3, -0.1, 0.3, 5.0;
  return {.mass_kg = 12.0, .inertia_kg_m2 = inertia};
}

fd::Wrench busy_wrench() {
  return {.force_inertial_n = {3.0, -40.0, 2.5}, .moment_body_nm = {0.7, -1.3, 0.4}};
}

fd::BodyState moving_state() {
  fd::BodyState s;
  s.position_m = {1.0, 2.0, 3.0};
  s.attitude = ff::from_euler_angles({.roll_rad = 0.2, .pitch_rad = -0.1, .yaw_rad = 0.5});
  return s;
}

}  // namespace

TEST(DofConstraints, AllFixedHoldsPoseBitwiseUnderLoad) {
  const fd::RigidBody6Dof body(coupled_body(), 9.81);
  fd::BodyState s = moving_state();
  const fd::BodyState s0 = s;
  for (int n = 0; n < 1000; ++n) s = body.step(s, busy_wrench(), 1e-3, fd::DofConstraints::all_fixed());
  EXPECT_EQ(s.position_m, s0.position_m);
  EXPECT_EQ(s.attitude.coeffs(), s0.attitude.coeffs());
  EXPECT_EQ(s.velocity_m_s, Eigen::Vector3d::Zero());
  EXPECT_EQ(s.body_rates_rad_s, Eigen::Vector3d::Zero());
  EXPECT_EQ(s.acceleration_m_s2, Eigen::Vector3d::Zero());
  EXPECT_EQ(s.angular_acceleration_rad_s2, Eigen::Vector3d::Zero());
  EXPECT_EQ(s.step, 1000);
}

TEST(DofConstraints, FixedDofsOfAMovingBodyStopAtOnceAndReportTheDeceleration) {
  const fd::RigidBody6Dof body(coupled_body(), 9.81);
  fd::BodyState s = moving_state();
  s.velocity_m_s = {4.0, -2.0, 1.0};
  s.body_rates_rad_s = {0.5, 0.25, -1.0};
  constexpr double dt = 0.0625;  // a power of two, so the quotients below are exact
  const fd::BodyState next = body.step(s, busy_wrench(), dt, fd::DofConstraints::all_fixed());
  EXPECT_EQ(next.position_m, s.position_m);
  EXPECT_EQ(next.attitude.coeffs(), s.attitude.coeffs());
  EXPECT_EQ(next.acceleration_m_s2, Eigen::Vector3d(-64.0, 32.0, -16.0));
  EXPECT_EQ(next.angular_acceleration_rad_s2, Eigen::Vector3d(-8.0, -4.0, 16.0));
}

// Captive pitch rig: translations and roll/yaw fixed, pitch (body z) free. The body turns
// about z only; the other rate and attitude components stay exactly zero even though the
// inertia couples them and the moment has all three components.
TEST(DofConstraints, SingleFreeRotationTurnsAboutThatAxisOnly) {
  const fd::MassProperties mp = coupled_body();
  const fd::RigidBody6Dof body(mp, 9.81);
  fd::DofConstraints c = fd::DofConstraints::all_fixed();
  c.mode[fd::dof::rotate_z] = DofMode::free;
  fd::BodyState s;
  const fd::Wrench w = busy_wrench();
  constexpr double dt = 1e-3;
  constexpr int steps = 2000;
  for (int n = 0; n < steps; ++n) s = body.step(s, w, dt, c);
  EXPECT_EQ(s.position_m, Eigen::Vector3d::Zero());
  EXPECT_EQ(s.body_rates_rad_s.x(), 0.0);
  EXPECT_EQ(s.body_rates_rad_s.y(), 0.0);
  EXPECT_EQ(s.attitude.x(), 0.0);
  EXPECT_EQ(s.attitude.y(), 0.0);
  // The free row of eq. 6 alone: I_zz ω̇_z = T_z (the products of inertia act on the rig).
  const double alpha = w.moment_body_nm.z() / mp.inertia_kg_m2(2, 2);
  const double t = steps * dt;
  EXPECT_NEAR(2.0 * std::atan2(s.attitude.z(), s.attitude.w()), 0.5 * alpha * t * t, 1e-12);
  EXPECT_NEAR(s.body_rates_rad_s.z(), alpha * t, 1e-12);
}

TEST(DofConstraints, PrescribedRatesAreExactAndPositionsIntegrateThem) {
  const fd::RigidBody6Dof body(coupled_body(), 9.81);
  fd::DofConstraints c;
  c.mode[fd::dof::translate_x] = DofMode::prescribed;
  c.prescribed_rate[fd::dof::translate_x] = 0.1;  // not a binary fraction on purpose
  c.mode[fd::dof::translate_y] = DofMode::fixed;
  c.mode[fd::dof::rotate_x] = DofMode::fixed;
  c.mode[fd::dof::rotate_z] = DofMode::fixed;
  c.mode[fd::dof::rotate_y] = DofMode::prescribed;
  c.prescribed_rate[fd::dof::rotate_y] = 0.3;  // yaw rate about body y
  fd::BodyState s;
  s.position_m = {0.0, 50.0, 0.0};
  constexpr double dt = 1e-3;
  constexpr int steps = 3000;
  for (int n = 0; n < steps; ++n) {
    s = body.step(s, busy_wrench(), dt, c);
    ASSERT_EQ(s.velocity_m_s.x(), 0.1);
    ASSERT_EQ(s.velocity_m_s.y(), 0.0);
    ASSERT_EQ(s.body_rates_rad_s, Eigen::Vector3d(0.0, 0.3, 0.0));
  }
  const double t = steps * dt;
  // First step ramps the rate from 0: x = 0.1 (t − dt/2); then the rate is constant.
  EXPECT_NEAR(s.position_m.x(), 0.1 * (t - 0.5 * dt), 1e-12);
  EXPECT_EQ(s.position_m.y(), 50.0);
  EXPECT_EQ(s.acceleration_m_s2.x(), 0.0);  // (0.1 − 0.1) / dt after the first step
  EXPECT_EQ(s.angular_acceleration_rad_s2, Eigen::Vector3d::Zero());
  // z is free: constant aerodynamic force 2.5 N on 12 kg.
  EXPECT_NEAR(s.position_m.z(), 0.5 * (2.5 / 12.0) * t * t, 1e-12);
  // Yaw about the body y axis, which stays the inertial y axis: ψ = 0.3 (t − dt/2).
  const ff::EulerAngles e = ff::euler_angles(s.attitude);
  EXPECT_NEAR(e.yaw_rad, 0.3 * (t - 0.5 * dt), 1e-12);
  EXPECT_EQ(s.attitude.x(), 0.0);
  EXPECT_EQ(s.attitude.z(), 0.0);
}

TEST(DofConstraints, FirstPrescribedStepReportsTheRampAcceleration) {
  const fd::RigidBody6Dof body(coupled_body(), 9.81);
  fd::DofConstraints c;
  c.mode[fd::dof::translate_z] = DofMode::prescribed;
  c.prescribed_rate[fd::dof::translate_z] = 2.0;
  c.mode[fd::dof::rotate_x] = DofMode::prescribed;
  c.prescribed_rate[fd::dof::rotate_x] = -0.5;
  const fd::BodyState s = body.step(fd::BodyState{}, {}, 0.25, c);
  EXPECT_EQ(s.acceleration_m_s2.z(), 8.0);
  EXPECT_EQ(s.angular_acceleration_rad_s2.x(), -2.0);
  EXPECT_EQ(s.position_m.z(), 0.25);  // ½ (2 + 0) · 0.25
  EXPECT_EQ(s.body_rates_rad_s.x(), -0.5);
}

// Two free rotations with one fixed: the fixed body-axis rate is exactly zero every step
// and the free rows still conserve what they should. With ω_x ≡ 0 and no moment, the
// energy ½(I_y ω_y² + I_z ω_z²) of a principal-axis body is conserved by the midpoint rule.
TEST(DofConstraints, FixedRollWithFreePitchAndYawKeepsRollRateZero) {
  const fd::RigidBody6Dof body({.mass_kg = 1.0, .inertia_kg_m2 = Eigen::Vector3d(1.0, 2.0, 3.0).asDiagonal()},
                               0.0);  // no gravity: the energy below is all rotational
  fd::DofConstraints c;
  c.mode[fd::dof::rotate_x] = DofMode::fixed;
  fd::BodyState s;
  s.body_rates_rad_s = {0.0, 0.4, 0.9};
  const double e0 = body.kinetic_energy(s);
  for (int n = 0; n < 5000; ++n) {
    s = body.step(s, {}, 1e-3, c);
    ASSERT_EQ(s.body_rates_rad_s.x(), 0.0);
  }
  // ω × Iω has no y or z component when ω_x = 0, so ω_y, ω_z stay constant; the x row
  // (I_y − I_z) ω_y ω_z is carried by the constraint moment.
  EXPECT_EQ(s.body_rates_rad_s, Eigen::Vector3d(0.0, 0.4, 0.9));
  EXPECT_NEAR(body.kinetic_energy(s), e0, 1e-15);
}
