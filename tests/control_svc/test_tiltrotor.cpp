// SPDX-License-Identifier: MIT
// The tiltrotor law of 000 §3.2 against the rotor-force model with collective and cyclic
// (rotor_force_model.hpp; the solver fixture itself ignores both): captive trim by
// collective, release, descent at 0.02 × c∞; and the sign of each channel.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <numbers>

#include "closed_loop_sim.hpp"
#include "control_test_files.hpp"
#include "pd_loop.hpp"

namespace flightsim::control {
namespace {

constexpr double deg = std::numbers::pi / 180.0;

TEST(Tiltrotor, EachChannelMovesTheRightRotorControl) {
  const scenario::Scenario s = testing::config("studies/000_descent_002.yaml");
  TiltrotorLaw law(s.aircraft, s.control);
  const TiltrotorTrim trim = law.default_trim();
  EXPECT_EQ(trim.rpm, 397.0);
  VehicleState st;
  Setpoint sp;
  sp.altitude_m = 0.0;
  sp.stopped = {false, false};
  const LawOutput level = law.step(st, sp, trim, 0.01);
  ASSERT_EQ(level.rotors.size(), 2u);
  for (const auto& r : level.rotors) {
    EXPECT_DOUBLE_EQ(r.collective_rad, trim.collective_rad);  // no error: trim
    EXPECT_EQ(r.cyclic_longitudinal_rad, 0.0);
    EXPECT_EQ(r.rpm, 397.0);
  }
  // Roll target > 0 (starboard down): the port (left, z < 0) rotor pulls harder.
  TiltrotorLaw l1(s.aircraft, s.control);
  sp.roll_rad = 2.0 * deg;
  auto out = l1.step(st, sp, trim, 0.01);
  EXPECT_GT(out.rotors[0].collective_rad, out.rotors[1].collective_rad);
  EXPECT_NEAR(out.rotors[0].collective_rad - trim.collective_rad, trim.collective_rad - out.rotors[1].collective_rad, 1e-15);
  // Pitch target > 0 (nose up): both disks tilt back together (θ1s > 0 on gimballed hubs).
  TiltrotorLaw l2(s.aircraft, s.control);
  sp.roll_rad = 0.0;
  sp.pitch_rad = 2.0 * deg;
  out = l2.step(st, sp, trim, 0.01);
  EXPECT_GT(out.rotors[0].cyclic_longitudinal_rad, 0.0);
  EXPECT_EQ(out.rotors[0].cyclic_longitudinal_rad, out.rotors[1].cyclic_longitudinal_rad);
  // Yaw target > 0 (nose to port): starboard disk forward, port disk back.
  TiltrotorLaw l3(s.aircraft, s.control);
  sp.pitch_rad = 0.0;
  sp.yaw_rad = 2.0 * deg;
  out = l3.step(st, sp, trim, 0.01);
  EXPECT_GT(out.rotors[0].cyclic_longitudinal_rad, 0.0);
  EXPECT_LT(out.rotors[1].cyclic_longitudinal_rad, 0.0);
  // Descent: less collective.
  TiltrotorLaw l4(s.aircraft, s.control);
  sp.yaw_rad = 0.0;
  sp.vertical = VerticalMode::climb_rate;
  sp.climb_rate_m_s = -6.8;
  out = l4.step(st, sp, trim, 0.01);
  EXPECT_LT(out.rotors[0].collective_rad, trim.collective_rad);
  EXPECT_GE(out.rotors[0].collective_rad, s.control.tiltrotor.collective_min_rad);
}

TEST(Tiltrotor, CaptiveTrimByCollectiveThenDescentAtTwoHundredthsOfTheSpeedOfSound) {
  // The true thrust 10 % below the design: the captive trim raises the collective by 1/0.9
  // (thrust ∝ collective in the model); released, the collective holds 6.8 m/s down.
  scenario::Scenario s = testing::config("studies/000_descent_002.yaml");
  s.time.dt_s = 0.004;
  s.time.steps = 5000;  // 20 s
  const auto samples = testing::fly(s, {.thrust_scale = 0.9});
  std::size_t release = 0;
  for (std::size_t n = 1; n < samples.size(); ++n) {
    if (samples[n].control.phase_index == 1) {
      release = n;
      break;
    }
  }
  ASSERT_GT(release, 0u);
  const double collective0 = s.aircraft.rotors[0].collective_rad;
  std::cout << "captive trim: released at " << samples[release].time_s << " s, collective "
            << samples[release - 1].control.rotors[0].collective_rad / deg << " deg (design " << collective0 / deg << ")\n";
  // Balanced within the study's 1 % (thrust ∝ collective here): 1 % of the collective.
  EXPECT_NEAR(samples[release - 1].control.rotors[0].collective_rad, collective0 / 0.9, 0.01 * collective0 / 0.9);
  for (std::size_t n = 0; n < release; ++n) ASSERT_EQ(samples[n].state.position_m.y(), 0.0) << n;

  const double target = 0.02 * 340.29;
  double worst_late = 0.0, max_attitude = 0.0;
  for (std::size_t n = release; n < samples.size(); ++n) {
    const auto& x = samples[n];
    if (x.time_s > samples[release].time_s + 10.0) {
      worst_late = std::max(worst_late, std::abs(-x.state.velocity_m_s.y() - target));
    }
    max_attitude = std::max({max_attitude, std::abs(x.euler.roll_rad), std::abs(x.euler.pitch_rad),
                             std::abs(x.euler.yaw_rad)});
  }
  std::cout << "descent: |v - 6.806 m/s| <= " << worst_late << " m/s from 10 s after release; max |angle| "
            << max_attitude / deg << " deg\n";
  EXPECT_LT(worst_late, 0.01 * target);
  EXPECT_LT(max_attitude, 1e-9);  // a symmetric model: nothing to disturb the attitude
}

// Released into a descent, the collective sits at its lower limit until the aircraft nears
// the commanded rate (000 §4.2): an integral summed meanwhile would hold the collective down
// past the target (measured on the V-22 in computed air: 25 m/s for a 13.6 m/s command).
TEST(PdLoop, TheIntegralHoldsWhileTheClampedOutputIsPushedFurtherOut) {
  const scenario::PdGains gains{.kp = 1.0, .kd = 0.0, .ki = 1.0};
  PdLoop plain(gains), guarded(gains);
  for (int k = 0; k < 100; ++k) {  // 1 s at an error of -2: the output -2 lies below lo = -1
    (void)plain.step(-2.0, 0.0, 0.01);
    (void)guarded.step_within(-2.0, 0.0, 0.01, -1.0, 1.0);
  }
  EXPECT_NEAR(plain.step(0.0, 0.0, 0.01), -2.0, 1e-12);  // ∫e dt = -2 stays in the output
  EXPECT_EQ(guarded.step_within(0.0, 0.0, 0.01, -1.0, 1.0), 0.0);
  // Within the limits, or pushed back from one, it integrates as the plain loop does.
  PdLoop inside(gains);
  for (int k = 0; k < 100; ++k) (void)inside.step_within(0.25, 0.0, 0.01, -1.0, 1.0);  // at most 0.5
  EXPECT_NEAR(inside.step_within(0.0, 0.0, 0.01, -1.0, 1.0), 0.25, 1e-12);
  EXPECT_NEAR(guarded.step_within(0.5, 0.0, 1.0, -1.0, 1.0), 0.5 + 0.5, 1e-12);
}

}  // namespace
}  // namespace flightsim::control
