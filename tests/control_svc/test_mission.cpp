// SPDX-License-Identifier: MIT
// Mission phase transitions, events and DOF modes, flown in-process on the fixture's
// rotor-force model.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <numbers>
#include <optional>

#include "closed_loop_sim.hpp"
#include "control_test_files.hpp"

namespace flightsim::control {
namespace {

constexpr double deg = std::numbers::pi / 180.0;

std::vector<std::size_t> transitions(const std::vector<testing::Sample>& samples) {
  std::vector<std::size_t> steps;
  for (std::size_t n = 1; n < samples.size(); ++n) {
    if (samples[n].control.phase_index != samples[n - 1].control.phase_index) steps.push_back(n);
  }
  return steps;
}

scenario::Scenario octo(const std::string& duration, const std::string& mission, const std::string& initial = "") {
  std::string text = testing::octorotor_scenario("time: {dt_s: 0.002, duration_s: " + duration + "}", "", mission);
  if (!initial.empty()) text.replace(text.find("initial: {position_m: [0, 0.5, 0]}"), 34, initial);
  return testing::scenario_from_text(text);
}

TEST(Mission, StableMeansEveryErrorInsideItsBoundForTheWholeHoldTime) {
  // Start rolled 3° and yawed: the hover phase ends the first step at which attitude, rates
  // and altitude have been inside the bounds continuously for hold_s.
  const scenario::Scenario s = octo(
      "4", "mission:\n  phases:\n"
           "    - {name: hover, kind: hover, altitude_m: 0.5,\n"
           "       until: {stable: {hold_s: 0.5, attitude_deg: 0.5, rate_deg_s: 1, altitude_m: 0.02}}}\n"
           "    - {name: stop, kind: hover, altitude_m: 0.5, stop_rotors: [FLU]}\n",
      "initial: {position_m: [0, 0.5, 0], attitude_deg: {roll: 3, yaw: 2, pitch: 0}}");
  const auto samples = testing::fly(s);
  const auto& c = s.mission.phases[0].until.stable;
  std::size_t expected = 0;
  double since = -1.0;
  for (std::size_t n = 0; n < samples.size(); ++n) {
    const auto& x = samples[n];
    const bool inside = std::abs(x.euler.roll_rad) <= c.attitude_rad && std::abs(x.euler.pitch_rad) <= c.attitude_rad &&
                        std::abs(x.euler.yaw_rad) <= c.attitude_rad &&
                        x.state.body_rates_rad_s.cwiseAbs().maxCoeff() <= c.rate_rad_s &&
                        std::abs(x.state.position_m.y() - 0.5) <= c.altitude_m &&
                        std::abs(x.state.velocity_m_s.y()) <= c.vertical_speed_m_s;
    if (!inside) since = -1.0;
    if (inside && since < 0.0) since = x.time_s;
    if (inside && x.time_s - since >= c.hold_s - 1e-9) {
      expected = n;
      break;
    }
  }
  ASSERT_GT(expected, 250u);  // not stable from the start
  EXPECT_EQ(transitions(samples), (std::vector<std::size_t>{expected}));
  std::cout << "stable after " << samples[expected].time_s << " s\n";
  // Events at that step: the phase change, then the rotor stop.
  const auto& events = samples[expected].control.events;
  ASSERT_EQ(events.size(), 2u);
  EXPECT_EQ(events[0].kind, "phase");
  EXPECT_EQ(events[0].text, "phase 2/2 'stop' (hover) starts: hover ended, stable for 0.5 s");
  EXPECT_EQ(events[1].kind, "rotor_stop");
  EXPECT_EQ(events[1].text, "stopped FLU at the start of 'stop'");
  EXPECT_EQ(samples[0].control.events.size(), 1u);  // the first phase's start
  EXPECT_EQ(samples[expected - 1].control.rotors[0].stopped, false);
  EXPECT_EQ(samples[expected].control.rotors[0].stopped, true);
  EXPECT_EQ(samples[expected].control.rotors[0].rpm, 0.0);
}

TEST(Mission, TimedEndsFallOnExactStepsAndZeroLengthPhasesCascade) {
  const scenario::Scenario s = octo("1", "mission:\n  phases:\n"
                                         "    - {name: a, kind: hover, until: {after_s: 0.3}}\n"
                                         "    - {name: b, kind: hover, until: {after_s: 0}}\n"
                                         "    - {name: c, kind: hover, until: {at_s: 0.7}}\n"
                                         "    - {name: d, kind: hover}\n");
  const auto samples = testing::fly(s);
  EXPECT_EQ(transitions(samples), (std::vector<std::size_t>{150, 350}));
  EXPECT_EQ(samples[150].control.phase_index, 2u);  // b lasted no step
  EXPECT_EQ(samples[150].control.events.size(), 2u);
  EXPECT_EQ(samples[350].control.phase, "d");
}

TEST(Mission, PrescribedAndFixedDofsAreHonouredByTheRigidBody) {
  const scenario::Scenario s = octo("0.5", "mission:\n  phases:\n"
                                           "    - {name: sink, kind: hover, dofs: {y: prescribed, roll: fixed},\n"
                                           "       prescribed: {y: -2.0}, until: {after_s: 0.2}}\n"
                                           "    - {name: free, kind: hover}\n",
                                    "initial: {position_m: [0, 5, 0], body_rates_deg_s: [10, 0, 0]}");
  const auto samples = testing::fly(s);
  for (std::size_t n = 1; n <= 100; ++n) {
    ASSERT_EQ(samples[n].state.velocity_m_s.y(), -2.0) << n;
    ASSERT_EQ(samples[n].state.body_rates_rad_s.x(), 0.0) << n;
  }
  // Trapezoidal position update (eqs. 7-8): the first step starts from rest.
  EXPECT_NEAR(samples[100].state.position_m.y(), 5.0 - 0.5 * 2.0 * 0.002 - 2.0 * (0.2 - 0.002), 1e-12);
  EXPECT_NE(samples[120].state.velocity_m_s.y(), -2.0);  // free again: the altitude loop acts
  EXPECT_EQ(samples[50].control.dofs[1], scenario::DofMode::prescribed);
  EXPECT_EQ(samples[150].control.dofs[1], scenario::DofMode::free);
}

TEST(Mission, CaptiveTrimByRpmFindsTheWeightRpmThenReleasesIntoHover) {
  // True thrust 20 % below the model: the trim must find n = 1930/√0.8 = 2157.8 rpm from
  // the measured lift while the body is held, and keep it after the release.
  const scenario::Scenario s = octo("4", "mission:\n  phases:\n"
                                         "    - {name: spin_up, kind: captive_trim, trim_by: rpm, trim_rate_per_s: 4,\n"
                                         "       until: {lift_balanced: {tolerance: 0.0005, hold_s: 0.1}}}\n"
                                         "    - {name: hover, kind: hover, altitude_m: 0.5}\n");
  const auto samples = testing::fly(s, {.thrust_scale = 0.8});
  const auto t = transitions(samples);
  ASSERT_EQ(t.size(), 1u);
  std::cout << "captive trim: lift balanced after " << samples[t[0]].time_s << " s, trim "
            << samples[t[0]].control.rotors[0].rpm << " rpm\n";
  for (std::size_t n = 0; n < t[0]; ++n) {
    ASSERT_EQ(samples[n].state.position_m.y(), 0.5) << n;
    ASSERT_EQ(samples[n].state.attitude.w(), 1.0) << n;
  }
  const double n_true = 1930.0 / std::sqrt(0.8);
  EXPECT_NEAR(samples[t[0]].control.rotors[0].rpm, n_true, 0.0005 * n_true);
  double worst = 0.0;
  for (std::size_t n = t[0]; n < samples.size(); ++n) worst = std::max(worst, std::abs(samples[n].state.position_m.y() - 0.5));
  EXPECT_LT(worst, 0.01);  // released in trim: the hover barely notices
}

TEST(Mission, CaptiveSpinUpRampsTheRotorsBeforeTrimming) {
  const scenario::Scenario s = octo("1.5", "mission:\n  phases:\n"
                                           "    - {name: spin_up, kind: captive_trim, trim_by: rpm, spin_up_s: 1.0,\n"
                                           "       until: {lift_balanced: {tolerance: 0.5, hold_s: 0.0}}}\n"
                                           "    - {name: hover, kind: hover, altitude_m: 0.5}\n");
  const auto samples = testing::fly(s, {.thrust_scale = 0.8});
  const auto t = transitions(samples);
  ASSERT_EQ(t.size(), 1u);
  // The lift is within 50 % of the weight from 0.71 s of the ramp on, but the phase waits for it.
  EXPECT_NEAR(samples[t[0]].time_s, 1.0, 1e-9);
  for (std::size_t n = 0; n < t[0]; ++n) {
    const double ramp = samples[n].time_s / 1.0;
    ASSERT_NEAR(samples[n].control.rotors[0].rpm, ramp * 1930.0, 1e-6 * 1930.0) << n;  // trim untouched
  }
}

struct TurnResult {
  std::size_t transitions = 0;
  double forward_end_s = -1.0, speed_at_turn_km_h = 0.0, turn_end_s = -1.0, z_travel_m = 0.0;
  double min_turn_speed_km_h = 1e9, max_turn_speed_km_h = 0.0, max_altitude_error_m = 0.0, max_turn_yaw_deg = 0.0;
  double min_turn_rpm = 1e9, max_turn_rpm = -1e9;
};

// Flies a study file on the thrust model T = A n², at 2 ms steps, for `duration_s`, with its
// turn's yaw target as `yaw` (nullopt: as the file says). Without the captive spin-up, which computed air
// needs and this model does not (its trim is T = A n² at the weight). The thrust model has no
// airframe moments: whatever turns the heading here is the yaw target.
TurnResult fly_turn(const std::string& file, std::optional<scenario::TurnYaw> yaw, double duration_s) {
  scenario::Scenario s = testing::config(file);
  s.mission.phases.erase(s.mission.phases.begin());
  if (yaw) s.mission.phases[1].turn_yaw = *yaw;
  s.control.octorotor_pd.trim_rpm = 0.0;
  s.time.dt_s = 0.002;
  s.time.steps = static_cast<std::int64_t>(std::lround(duration_s / s.time.dt_s));
  TurnResult r;
  const auto samples = testing::fly(s);
  const auto t = transitions(samples);
  r.transitions = t.size();
  if (t.empty()) return r;
  auto speed_km_h = [&](std::size_t n) {
    VehicleState v;
    v.velocity_m_s = samples[n].state.velocity_m_s;
    v.attitude = samples[n].state.attitude;
    return flight_angles(v).forward_speed_m_s * 3.6;
  };
  r.forward_end_s = samples[t[0]].time_s;
  r.speed_at_turn_km_h = speed_km_h(t[0]);
  const std::size_t end = t.size() >= 2 ? t[1] : samples.size() - 1;
  if (t.size() >= 2) {
    r.turn_end_s = samples[end].time_s;
    EXPECT_GE(std::abs(samples[end].euler.yaw_rad), std::numbers::pi / 2.0);
    EXPECT_LT(std::abs(samples[end - 1].euler.yaw_rad), std::numbers::pi / 2.0);
  }
  r.z_travel_m = samples[end].state.position_m.z() - samples[t[0]].state.position_m.z();
  for (std::size_t n = t[0]; n < end; ++n) {
    r.min_turn_speed_km_h = std::min(r.min_turn_speed_km_h, speed_km_h(n));
    r.max_turn_speed_km_h = std::max(r.max_turn_speed_km_h, speed_km_h(n));
    r.max_altitude_error_m = std::max(r.max_altitude_error_m, std::abs(samples[n].state.position_m.y() - 10.0));
    r.max_turn_yaw_deg = std::max(r.max_turn_yaw_deg, std::abs(samples[n].euler.yaw_rad) / deg);
    for (const auto& rotor : samples[n].control.rotors) {
      r.min_turn_rpm = std::min(r.min_turn_rpm, rotor.rpm);
      r.max_turn_rpm = std::max(r.max_turn_rpm, rotor.rpm);
    }
  }
  std::cout << file << ": forward phase ends at " << r.forward_end_s << " s at " << r.speed_at_turn_km_h
            << " km/h; turn ends at " << r.turn_end_s << " s after " << r.z_travel_m << " m along z; speed in turn "
            << r.min_turn_speed_km_h << ".." << r.max_turn_speed_km_h << " km/h; |yaw| <= " << r.max_turn_yaw_deg
            << " deg; rpm " << r.min_turn_rpm << ".." << r.max_turn_rpm << "; altitude error <= " << r.max_altitude_error_m
            << " m\n";
  return r;
}

TEST(Mission, WindStudyTurnStartsWithinTwoKmhOfTargetAndHoldsTheYawAsThePapersLaw) {
  // The files fly the papers' law: only the roll target changes. With nothing but the loops
  // to turn the heading (this model has no airframe moment), the yaw stays put and the bank
  // carries the track toward -z; 5 s into the turn (the forward phase ends at about 6 s; later
  // the bank's unchecked sideways acceleration leaves the speed loop nothing to hold).
  for (const char* file : {"studies/003_accelerating_turn_headwind_00kmh.yaml",
                           "studies/003_constant_speed_turn_headwind_00kmh.yaml"}) {
    ASSERT_EQ(testing::config(file).mission.phases[2].turn_yaw, scenario::TurnYaw::held) << file;
    const TurnResult r = fly_turn(file, std::nullopt, 11.0);
    EXPECT_EQ(r.transitions, 1u) << file;
    EXPECT_NEAR(r.speed_at_turn_km_h, 60.0, 2.0) << file;
    // Constant speed: its speed loop swings the pitch (41-82 km/h here, the bank's sideways pull
    // unchecked), and a pitch rate at 30° of roll moves the Euler yaw; the yaw loop brings it back.
    const bool accelerating = std::string(file).find("accelerating") != std::string::npos;
    EXPECT_LT(r.max_turn_yaw_deg, accelerating ? 1.0 : 20.0) << file;
    EXPECT_LT(r.z_travel_m, -10.0) << file;
    EXPECT_LT(r.max_altitude_error_m, 1.0) << file;
  }
  // Free: the yaw loop damps the rate only; still nothing turns the heading here.
  const TurnResult free = fly_turn("studies/003_accelerating_turn_headwind_00kmh.yaml", scenario::TurnYaw::free, 11.0);
  EXPECT_EQ(free.transitions, 1u);
  EXPECT_LT(free.max_turn_yaw_deg, 1.0);
}

TEST(Mission, WindStudyTurnWithCoordinatedYawEndsPastNinetyDegreesYaw) {
  const TurnResult acc = fly_turn("studies/003_accelerating_turn_headwind_00kmh.yaml", scenario::TurnYaw::coordinated, 20.0);
  const TurnResult cst = fly_turn("studies/003_constant_speed_turn_headwind_00kmh.yaml", scenario::TurnYaw::coordinated, 20.0);
  for (const TurnResult* r : {&acc, &cst}) {
    EXPECT_EQ(r->transitions, 2u);
    EXPECT_NEAR(r->speed_at_turn_km_h, 60.0, 2.0);
    EXPECT_GT(r->forward_end_s, 2.0);
    EXPECT_LT(r->z_travel_m, -10.0);  // the turn goes toward -z (003 Fig. 11)
    EXPECT_LT(r->max_altitude_error_m, 1.0);
  }
  // Accelerating keeps the nose down and speeds up through the turn; constant speed holds 60.
  EXPECT_GT(acc.max_turn_speed_km_h, 70.0);
  // (P-only speed loop: the coordinated yaw leads the velocity, so it sags by a few km/h.)
  EXPECT_NEAR(cst.min_turn_speed_km_h, 60.0, 4.5);
  EXPECT_NEAR(cst.max_turn_speed_km_h, 60.0, 2.0);
  // A faster turn covers a wider arc: more lateral travel when accelerating.
  EXPECT_LT(acc.z_travel_m, cst.z_travel_m);
}

}  // namespace
}  // namespace flightsim::control
