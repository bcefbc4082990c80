// SPDX-License-Identifier: MIT
// The mixing matrix of 001 eqs. 11–13 and the failure-aware allocation.
#include <gtest/gtest.h>

#include <Eigen/Dense>

#include "control_test_files.hpp"
#include "fixture/fixture_load.hpp"
#include "mixing.hpp"

namespace flightsim::control {
namespace {

const scenario::Aircraft& octorotor() {
  static const scenario::Aircraft a = testing::config("demo.yaml").aircraft;
  return a;
}

std::vector<bool> active_except(std::initializer_list<std::size_t> stopped) {
  std::vector<bool> active(8, true);
  for (const std::size_t i : stopped) active[i] = false;
  return active;
}

TEST(ControlMixing, RowsAreOnesArmsAndSpinDirections) {
  const MixerRows m = mixer_rows(octorotor());
  ASSERT_EQ(m.cols(), 8);
  const double arm = std::hypot(1.2, 1.2);
  EXPECT_DOUBLE_EQ(mixing_arm_m(octorotor()), arm);
  // FLU: hub (1.2, 0.75, -1.2), spin +1.
  EXPECT_DOUBLE_EQ(m(0, 0), 1.0);
  EXPECT_DOUBLE_EQ(m(1, 0), 1.2 / arm);   // −z̄: a left rotor rolls starboard-down (φ > 0)
  EXPECT_DOUBLE_EQ(m(2, 0), 1.2 / arm);   // x̄: a front rotor pitches nose-up
  EXPECT_DOUBLE_EQ(m(3, 0), -1.0);        // e_p = −spin
  EXPECT_DOUBLE_EQ(m.row(3).sum(), 0.0);  // four each way
}

TEST(ControlMixing, AllocationIsARightInverseAndMinimumNorm) {
  const MixerRows m = mixer_rows(octorotor());
  const Allocation a = allocation_matrix(m, std::vector<bool>(8, true));
  EXPECT_LT((m * a - Eigen::Matrix4d::Identity()).cwiseAbs().maxCoeff(), 1e-14);
  // D = M u lies in the row space of M̄: orthogonal to every D that M̄ cannot see.
  const Eigen::MatrixXd null = Eigen::FullPivLU<Eigen::MatrixXd>(m).kernel();
  ASSERT_EQ(null.cols(), 4);
  EXPECT_LT((null.transpose() * a).cwiseAbs().maxCoeff(), 1e-14);
}

TEST(ControlMixing, AllocationReproducesCommandedThrottleRollPitchYaw) {
  const MixerRows m = mixer_rows(octorotor());
  const Allocation a = allocation_matrix(m, std::vector<bool>(8, true));
  const Eigen::Vector4d u(800.0, -120.0, 45.0, 300.0);
  EXPECT_LT((m * (a * u) - u).cwiseAbs().maxCoeff(), 1e-11);
  // Pure throttle: every rotor the same; pure rudder: ±u/8 by spin direction.
  const Eigen::VectorXd throttle = a * Eigen::Vector4d(800.0, 0, 0, 0);
  for (Eigen::Index i = 0; i < 8; ++i) EXPECT_NEAR(throttle(i), 100.0, 1e-12);
  const Eigen::VectorXd rudder = a * Eigen::Vector4d(0, 0, 0, 80.0);
  for (Eigen::Index i = 0; i < 8; ++i) EXPECT_NEAR(rudder(i), -10.0 * octorotor().rotors[i].spin, 1e-12);
}

TEST(ControlMixing, AileronAloneRollsTheFixtureWithoutPitchYawOrLiftToFirstOrder) {
  // Through the fixture's load (T = A n², Q = B n²), a small aileron changes M_x at first
  // order and the other three only at second order (∝ ε²).
  const scenario::Scenario s = testing::config("demo.yaml");
  const Allocation a = allocation_matrix(mixer_rows(s.aircraft), std::vector<bool>(8, true));
  const auto load_at = [&](double eps) {
    const Eigen::VectorXd d = a * Eigen::Vector4d(0, eps, 0, 0);
    std::vector<double> rpm(8);
    for (std::size_t i = 0; i < 8; ++i) rpm[i] = 1930.0 + d(static_cast<Eigen::Index>(i));
    return fixture::fixture_load(s, rpm);
  };
  const auto base = load_at(0.0);
  for (const double eps : {1.0, 10.0}) {
    const auto l = load_at(eps);
    const double roll = l.moment_body_nm.x() - base.moment_body_nm.x();
    // M_x = 2 A n0 · arm · u_R at first order.
    EXPECT_NEAR(roll, 2.0 * s.aircraft.thrust_coefficient_n_per_rpm2 * 1930.0 * mixing_arm_m(s.aircraft) * eps,
                1e-9 * std::abs(roll));
    EXPECT_LT(std::abs(l.moment_body_nm.z() - base.moment_body_nm.z()), 1e-9);  // symmetric: exactly none
    EXPECT_LT(std::abs(l.moment_body_nm.y() - base.moment_body_nm.y()), 1e-9);
    const double lift = l.force_body_n.y() - base.force_body_n.y();
    EXPECT_GT(lift, 0.0);  // the ε² term: (n0 + d)² + (n0 − d)² > 2 n0²
    // Exactly A Σ d_i² for d = M (0, ε, 0, 0).
    const Eigen::VectorXd d = a * Eigen::Vector4d(0, eps, 0, 0);
    EXPECT_NEAR(lift, s.aircraft.thrust_coefficient_n_per_rpm2 * d.squaredNorm(), 1e-9);
  }
}

TEST(ControlMixing, FailureAwareAllocationIsZeroOnStoppedRotorsAndStillExact) {
  const MixerRows m = mixer_rows(octorotor());
  for (const auto& stopped : {active_except({0}), active_except({0, 1}), active_except({0, 7})}) {
    const Allocation a = allocation_matrix(m, stopped);
    for (std::size_t i = 0; i < 8; ++i) {
      if (!stopped[i]) {
        EXPECT_EQ(a.row(static_cast<Eigen::Index>(i)).cwiseAbs().maxCoeff(), 0.0) << i;
      }
    }
    EXPECT_LT((m * a - Eigen::Matrix4d::Identity()).cwiseAbs().maxCoeff(), 1e-13);
  }
}

TEST(ControlMixing, RotorsThatCannotPitchTheAircraftAreRejected) {
  // Only the four rear rotors: pitch row ∝ throttle row, M̄ M̄ᵀ singular.
  EXPECT_THROW((void)allocation_matrix(mixer_rows(octorotor()), active_except({0, 1, 2, 3})), std::invalid_argument);
}

}  // namespace
}  // namespace flightsim::control
