// SPDX-License-Identifier: MIT
// to_resolved_yaml writes every value; load_scenario reads it back to an equal Scenario.
#include <gtest/gtest.h>

#include <numbers>

#include "scenario_test_files.hpp"

namespace flightsim::scenario {
namespace {

// Loads the resolved text of `s` back; equal to `s` apart from where it was read from.
void expect_round_trip(const Scenario& s) {
  testing::TempDir dir;
  const std::string text = to_resolved_yaml(s);
  Scenario back = load_scenario(dir.write("resolved.yaml", text));
  EXPECT_EQ(back.aircraft.source_file, back.source_file);  // the aircraft is inline now
  back.source_file = s.source_file;
  back.aircraft.source_file = s.aircraft.source_file;
  EXPECT_TRUE(back == s) << text;
  // And the text is a fixpoint, apart from the provenance header.
  const auto body = [](const std::string& t) { return t.substr(t.find("\nname:")); };
  EXPECT_EQ(body(to_resolved_yaml(back)), body(text));
}

TEST(ScenarioRoundTrip, EveryScenarioInConfigsSurvivesResolvedYaml) {
  int count = 0;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(testing::configs_dir)) {
    if (entry.path().extension() != ".yaml" || entry.path().parent_path().filename() == "aircraft") continue;
    SCOPED_TRACE(entry.path().string());
    expect_round_trip(load_scenario(entry.path()));
    ++count;
  }
  EXPECT_GE(count, 6);
}

TEST(ScenarioRoundTrip, NonDefaultValuesAndAwkwardNumbersSurvive) {
  testing::TempDir dir;
  const auto file = dir.write(
      "s.yaml", testing::minimal_scenario_head() +
                    "description: \"quotes \\\" and: colons, # hashes\"\n"
                    "solver: {model: euler, ranks: 7, rotor_model: resolved,\n"
                    "         fixture: {force_body_n: [0.1, -2e-300, 1e300], moment_body_nm: [1, 2, 3], rotor_thrust: false}}\n"
                    "bus: {domain_id: 42, peer_timeout_s: 0.3, startup_timeout_s: 7}\n"
                    "initial: {position_m: [1, 2, 3], velocity_km_h: [1, 2, 3], attitude_deg: {roll: 1, yaw: 2, pitch: 3},\n"
                    "          body_rates_deg_s: [0.1, 0.2, 0.3]}\n"
                    "dynamics: {gravity_m_s2: 1.62, dofs: {x: fixed, pitch: fixed}}\n"
                    "control: {law: octorotor_pd, rpm_min: -4000, rpm_max: 4000, rpm_limited: false,\n"
                    "          open_loop: {rpm: 1234.5, rpm_per_rotor: {FLU: 0, RRL: -1930}, tilt_deg: 12.5},\n"
                    "          octorotor_pd: {allocation: failure_aware, trim_rpm: 1900.5, roll: {kp: 1, kd: 2, ki: 3},\n"
                    "            pitch: {kp: 0.1, kd: 0.2}, yaw: {kp: 1e5, kd: 0}, altitude: {kp: 7, kd: 3},\n"
                    "            climb_rate: {kp: 1, kd: 0}, speed: {kp: 0.05, kd: 0.01}},\n"
                    "          tiltrotor: {collective_min_deg: -5, collective_max_deg: 33.3, cyclic_max_rad: 0.1,\n"
                    "            descent_rate: {kp: 1, kd: 0}, altitude: {kp: 1, kd: 0}, roll: {kp: 1, kd: 0},\n"
                    "            pitch: {kp: 1, kd: 0}, yaw: {kp: 1, kd: 0}}}\n"
                    "mission:\n"
                    "  phases:\n"
                    "    - {name: spin, kind: captive_trim, trim_by: collective, trim_rate_per_s: 0.7,\n"
                    "       dofs: {y: prescribed, pitch: free}, prescribed: {y: -0.3},\n"
                    "       until: {lift_balanced: {tolerance: 0.01, hold_s: 0.3}}}\n"
                    "    - {name: h, kind: hover, altitude_m: 2.5, attitude_deg: {roll: 1.5, yaw: -3, pitch: 7},\n"
                    "       until: {stable: {hold_s: 0.25, attitude_deg: 0.3, rate_deg_s: 2, altitude_m: 0.1}}}\n"
                    "    - {name: d, kind: descent, descent_rate_mach: 0.02, until: {after_s: 1.5}}\n"
                    "    - {name: f, kind: forward, speed_km_h: 33.3, stop_rotors: [FLU, RRL],\n"
                    "       until: {speed_within_km_h: 2}}\n"
                    "    - {name: t, kind: turn, turn_mode: constant_speed, turn_yaw: coordinated, speed_m_s: 10,\n"
                    "       until: {yaw_beyond_deg: 45}}\n"
                    "    - {name: e, kind: hover, until: {at_s: 9.5}}\n"
                    "    - {name: last, kind: hover}\n"
                    "wind: {speed_km_h: 30, from_heading_deg: 33.3}\n"
                    "output: {record: false, video: false, log_level: trace}\n");
  const Scenario s = load_scenario(file);
  EXPECT_EQ(s.description, "quotes \" and: colons, # hashes");
  EXPECT_EQ(s.control.open_loop.rpm_per_rotor.at("RRL"), -1930.0);
  EXPECT_DOUBLE_EQ(s.control.open_loop.tilt_rad, 12.5 * std::numbers::pi / 180.0);
  EXPECT_EQ(s.dynamics.dofs[5], DofMode::fixed);
  EXPECT_EQ(s.dynamics.dofs[4], DofMode::free);
  EXPECT_EQ(s.solver.fixture.force_body_n[1], -2e-300);
  ASSERT_EQ(s.mission.phases.size(), 7u);
  EXPECT_EQ(s.mission.phases[0].dofs[0], DofMode::fixed);       // captive_trim: fixed unless said
  EXPECT_EQ(s.mission.phases[0].dofs[1], DofMode::prescribed);
  EXPECT_EQ(s.mission.phases[0].dofs[5], DofMode::free);
  EXPECT_EQ(s.mission.phases[0].prescribed[1], -0.3);
  EXPECT_EQ(s.mission.phases[3].stop_rotors, (std::vector<std::string>{"FLU", "RRL"}));
  EXPECT_FALSE(s.mission.phases[2].has_altitude);
  expect_round_trip(s);
}

}  // namespace
}  // namespace flightsim::scenario
