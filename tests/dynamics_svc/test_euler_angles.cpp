// SPDX-License-Identifier: MIT
// Sequence R = R_y(yaw) R_z(pitch) R_x(roll) in x forward, y up, z starboard axes.
#include <cmath>
#include <numbers>
#include <random>

#include <gtest/gtest.h>

#include "frames/euler_angles.hpp"

namespace ff = flightsim::frames;
using std::numbers::pi;

namespace {

// q and −q are the same attitude.
double attitude_distance(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) {
  return std::min((a.coeffs() - b.coeffs()).norm(), (a.coeffs() + b.coeffs()).norm());
}

}  // namespace

TEST(EulerAngles, SignConventionsOfEachAngle) {
  const double a = 0.3;
  const Eigen::Vector3d nose_pitched = ff::from_euler_angles({.roll_rad = 0, .pitch_rad = a, .yaw_rad = 0}) *
                                       Eigen::Vector3d::UnitX();
  EXPECT_LE((nose_pitched - Eigen::Vector3d(std::cos(a), std::sin(a), 0.0)).norm(), 1e-15);  // nose up
  const Eigen::Vector3d top_rolled = ff::from_euler_angles({.roll_rad = a, .pitch_rad = 0, .yaw_rad = 0}) *
                                     Eigen::Vector3d::UnitY();
  EXPECT_LE((top_rolled - Eigen::Vector3d(0.0, std::cos(a), std::sin(a))).norm(), 1e-15);  // to starboard
  const Eigen::Vector3d nose_yawed = ff::from_euler_angles({.roll_rad = 0, .pitch_rad = 0, .yaw_rad = a}) *
                                     Eigen::Vector3d::UnitX();
  EXPECT_LE((nose_yawed - Eigen::Vector3d(std::cos(a), 0.0, -std::sin(a))).norm(), 1e-15);  // to port
}

TEST(EulerAngles, SequenceIsYawThenPitchThenRoll) {
  const ff::EulerAngles e{.roll_rad = 0.4, .pitch_rad = -0.7, .yaw_rad = 2.1};
  const Eigen::Matrix3d want = (Eigen::AngleAxisd(e.yaw_rad, Eigen::Vector3d::UnitY()) *
                                Eigen::AngleAxisd(e.pitch_rad, Eigen::Vector3d::UnitZ()) *
                                Eigen::AngleAxisd(e.roll_rad, Eigen::Vector3d::UnitX()))
                                   .toRotationMatrix();
  EXPECT_LE((ff::from_euler_angles(e).toRotationMatrix() - want).norm(), 1e-15);
}

TEST(EulerAngles, RoundTripAnglesToQuaternionAndBack) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> full(-pi, pi);
  std::uniform_real_distribution<double> half(-0.49 * pi, 0.49 * pi);
  double worst = 0.0;
  for (int k = 0; k < 10000; ++k) {
    const ff::EulerAngles e{.roll_rad = full(rng), .pitch_rad = half(rng), .yaw_rad = full(rng)};
    const ff::EulerAngles back = ff::euler_angles(ff::from_euler_angles(e));
    worst = std::max({worst, std::abs(back.roll_rad - e.roll_rad), std::abs(back.pitch_rad - e.pitch_rad),
                      std::abs(back.yaw_rad - e.yaw_rad)});
  }
  // Roll and yaw lose ~ε/cos(pitch) near the pole; 0.49π keeps that below 1e-13.
  EXPECT_LE(worst, 1e-12);
}

TEST(EulerAngles, RoundTripQuaternionToAnglesAndBack) {
  std::mt19937_64 rng(11);
  std::normal_distribution<double> n(0.0, 1.0);
  for (int k = 0; k < 10000; ++k) {
    const Eigen::Quaterniond q = Eigen::Quaterniond(n(rng), n(rng), n(rng), n(rng)).normalized();
    const ff::EulerAngles e = ff::euler_angles(q);
    ASSERT_LE(std::abs(e.pitch_rad), pi / 2);
    ASSERT_LE(attitude_distance(ff::from_euler_angles(e), q), 1e-14);
  }
}

TEST(EulerAngles, GimbalLockKeepsTheAttitude) {
  for (const double pitch : {pi / 2, -pi / 2}) {
    const ff::EulerAngles e{.roll_rad = 0.3, .pitch_rad = pitch, .yaw_rad = -1.2};
    const Eigen::Quaterniond q = ff::from_euler_angles(e);
    const ff::EulerAngles back = ff::euler_angles(q);
    EXPECT_EQ(back.roll_rad, 0.0);
    EXPECT_NEAR(back.pitch_rad, pitch, 1e-7);
    EXPECT_LE(attitude_distance(ff::from_euler_angles(back), q), 1e-14);
  }
}
