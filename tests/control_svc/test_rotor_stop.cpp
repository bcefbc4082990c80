// SPDX-License-Identifier: MIT
// 001 §4.1: a sudden stop of FLU in hover; the other seven rotors hold the attitude.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <numbers>

#include "closed_loop_sim.hpp"
#include "control_test_files.hpp"

namespace flightsim::control {
namespace {

constexpr double deg = 180.0 / std::numbers::pi;

struct StopResult {
  double stop_time_s = -1.0;
  double max_abs_deg[3] = {0, 0, 0};  // roll, pitch, yaw after the stop
  double final_deg[3] = {0, 0, 0};
  double final_altitude_m = 0.0;
  double min_altitude_m = 1e9;
  std::vector<double> final_rpm;
};

StopResult fly_stop(scenario::Scenario s) {
  StopResult r;
  const auto samples = testing::fly(s);
  for (const auto& x : samples) {
    if (r.stop_time_s < 0.0 && x.control.phase_index == 1) r.stop_time_s = x.time_s;
    if (r.stop_time_s < 0.0) continue;
    const double a[3] = {x.euler.roll_rad * deg, x.euler.pitch_rad * deg, x.euler.yaw_rad * deg};
    for (int k = 0; k < 3; ++k) r.max_abs_deg[k] = std::max(r.max_abs_deg[k], std::abs(a[k]));
    r.min_altitude_m = std::min(r.min_altitude_m, x.state.position_m.y());
  }
  const auto& last = samples.back();
  r.final_deg[0] = last.euler.roll_rad * deg;
  r.final_deg[1] = last.euler.pitch_rad * deg;
  r.final_deg[2] = last.euler.yaw_rad * deg;
  r.final_altitude_m = last.state.position_m.y();
  for (const auto& rotor : last.control.rotors) r.final_rpm.push_back(rotor.rpm);
  return r;
}

void print(const char* label, const StopResult& r) {
  std::cout << label << ": stop at " << r.stop_time_s << " s; max |roll| " << r.max_abs_deg[0] << " deg, |pitch| "
            << r.max_abs_deg[1] << " deg, |yaw| " << r.max_abs_deg[2] << " deg; final roll/pitch/yaw "
            << r.final_deg[0] << " " << r.final_deg[1] << " " << r.final_deg[2] << " deg; altitude min "
            << r.min_altitude_m << " final " << r.final_altitude_m << " m; rpm";
  for (double n : r.final_rpm) std::cout << ' ' << n;
  std::cout << '\n';
}

// A study's stop case (001) on the thrust model T = A n², at the fixture demo's former step of
// 2 ms: without the captive spin-up, which computed air needs and this model does not (its
// trim is T = A n² at the weight, 1930 rpm).
scenario::Scenario stop_case(const std::string& file, std::int64_t steps) {
  scenario::Scenario s = testing::config(file);
  s.mission.phases.erase(s.mission.phases.begin());
  s.control.octorotor_pd.trim_rpm = 0.0;
  s.time.dt_s = 0.002;
  s.time.steps = steps;
  return s;
}

scenario::Scenario flu_stop_case() { return stop_case("studies/001_flu_stop.yaml", 2500); }

TEST(RotorStop, FluStopWithTheStudysFixedMixingKeepsTheAttitudeWithASmallTilt) {
  // 001 §4.1 / Fig. 8: after the stop the attitude is kept with a 4° pitch tilt, a larger
  // roll ("due to the control gain") and some yaw; FLL, FRL and RLL speed up, RRL slows.
  // The study file's loops (attitude ω ≈ 11 rad/s, placed for the pair stop) leave about 0.5°
  // of pitch and 1.2° of roll on this model (the demo's, ω ≈ 4 rad/s, left 3.9° and 5°).
  const StopResult r = fly_stop(flu_stop_case());
  print("001 FLU stop (fixed allocation)", r);
  EXPECT_NEAR(r.stop_time_s, 0.5, 1e-9);  // stable from the start, held for 0.5 s
  EXPECT_LT(r.max_abs_deg[1], 5.0);
  EXPECT_GT(r.max_abs_deg[1], 0.3);
  EXPECT_NEAR(r.final_deg[1], -0.48, 0.1);  // nose down toward the lost front-left thrust
  EXPECT_LT(r.max_abs_deg[0], 12.0);
  EXPECT_NEAR(r.final_deg[0], -1.2, 0.2);   // port side down
  EXPECT_LT(r.max_abs_deg[2], 5.0);
  EXPECT_GT(r.min_altitude_m, 0.2);
  const auto& n = r.final_rpm;  // FLU FLL FRU FRL RLU RLL RRU RRL
  EXPECT_EQ(n[0], 0.0);
  EXPECT_GT(n[1], 2200.0);  // FLL takes over below FLU
  EXPECT_GT(n[3], 2200.0);  // FRL
  EXPECT_GT(n[5], 2200.0);  // RLL
  EXPECT_LT(n[7], 1600.0);  // RRL, diagonal to FLU
}

TEST(RotorStop, FailureAwareAllocationHoldsAttitudeAndAltitudeExactlyAgainstTheThrustModel) {
  // Re-allocating thrust over the seven turning rotors cancels the stop at once when the
  // controller's T = A n² is the truth (as with the fixture): round-off only.
  scenario::Scenario s = flu_stop_case();
  s.control.octorotor_pd.allocation = scenario::Allocation::failure_aware;
  const StopResult r = fly_stop(s);
  print("001 FLU stop (failure aware)", r);
  for (int k = 0; k < 3; ++k) EXPECT_LT(r.max_abs_deg[k], 1e-9) << k;
  EXPECT_NEAR(r.final_altitude_m, 0.5, 1e-9);
  EXPECT_EQ(r.final_rpm[0], 0.0);
  EXPECT_NEAR(r.final_rpm[2], 1930.0, 1e-6);  // FRU, RLU, RRU unchanged
}

TEST(RotorStop, PairStopWithLimitsCrashesAndWithoutLimitsFailureAwareRecovers) {
  // 001 §4.2: FLU-FLL stop with 0..4000 rpm: the aircraft cannot hold on and crashes.
  scenario::Scenario s = stop_case("studies/001_flu_fll_stop_limited.yaml", 2000);
  const StopResult limited = fly_stop(s);
  print("FLU-FLL limited", limited);
  EXPECT_LT(limited.min_altitude_m, -3.0);  // within 4 s
  EXPECT_GT(limited.max_abs_deg[0], 90.0);  // tumbles
  // 001 §4.3: without limits the study's fixed mixing recovers with the diagonal pair RRU-RRL
  // turning in reverse (in computed air both reverse within 0.46 s, down to -350..-1400 rpm):
  // about 10° of roll at most, 7.4° left by the PD loops, 0.26 m of height lost. (With the
  // demo's slower loops this model, and the computed air, lost the attitude.)
  s.control.rpm_limited = false;
  const StopResult fixed_unlimited = fly_stop(s);
  print("FLU-FLL unlimited, fixed mixing", fixed_unlimited);
  EXPECT_LT(fixed_unlimited.max_abs_deg[0], 15.0);
  EXPECT_LT(std::abs(fixed_unlimited.final_deg[0]), 10.0);
  EXPECT_LT(fixed_unlimited.max_abs_deg[1], 8.0);
  EXPECT_GT(fixed_unlimited.min_altitude_m, 0.2);
  for (int k : {6, 7}) {  // RRU, RRL in reverse, pushing down
    EXPECT_LT(fixed_unlimited.final_rpm[k], -150.0) << k;
    EXPECT_GT(fixed_unlimited.final_rpm[k], -400.0) << k;
  }
  // Failure-aware without limits: the diagonal pair RRU-RRL unloads to zero thrust and the
  // other four carry the weight at 1930·√2 rpm.
  s.control.octorotor_pd.allocation = scenario::Allocation::failure_aware;
  const StopResult aware = fly_stop(s);
  print("FLU-FLL unlimited, failure aware", aware);
  for (int k = 0; k < 3; ++k) EXPECT_LT(aware.max_abs_deg[k], 1e-9) << k;
  EXPECT_NEAR(aware.final_altitude_m, 0.5, 1e-9);
  EXPECT_NEAR(aware.final_rpm[2], 1930.0 * std::sqrt(2.0), 1e-6);
  EXPECT_LT(std::abs(aware.final_rpm[6]), 1e-3);
}

}  // namespace
}  // namespace flightsim::control
