// SPDX-License-Identifier: MIT
// The mission section and the closed-loop laws' gains: every error class reported with its
// key path, what was expected and a hint; all of them in one report.
#include <gtest/gtest.h>

#include <numbers>

#include "scenario_test_files.hpp"

namespace flightsim::scenario {
namespace {

using testing::issues_of;
using testing::minimal_scenario_head;

const std::string pd_gains =
    "control:\n  law: octorotor_pd\n  octorotor_pd: {roll: {kp: 1, kd: 1}, pitch: {kp: 1, kd: 1}, yaw: {kp: 1, kd: 1},\n"
    "    altitude: {kp: 1, kd: 1}, climb_rate: {kp: 1, kd: 1}, speed: {kp: 1, kd: 1}}\n";

struct MissionErrors : ::testing::Test {
  testing::TempDir dir;
  std::vector<Issue> issues(const std::string& mission) {
    return issues_of(dir.write("s.yaml", minimal_scenario_head() + pd_gains + mission));
  }
  Scenario load(const std::string& mission) {
    return load_scenario(dir.write("ok.yaml", minimal_scenario_head() + pd_gains + mission));
  }
};

// key, expected, found, hint of each issue, for compact comparison.
std::vector<std::string> summary(const std::vector<Issue>& issues) {
  std::vector<std::string> out;
  for (const Issue& i : issues) out.push_back(i.key + " | " + i.expected + " | " + i.found + " | " + i.hint);
  return out;
}

TEST_F(MissionErrors, AValidMissionLoadsWithItsUnitsConverted) {
  const Scenario s = load(
      "mission:\n  phases:\n"
      "    - {name: a, kind: hover, altitude_m: 2, attitude_deg: {roll: 0, yaw: 90, pitch: 0}, until: {after_s: 1}}\n"
      "    - {name: b, kind: forward, speed_km_h: 36, attitude_deg: {pitch: -15}, until: {speed_within_km_h: 3.6}}\n"
      "    - {name: c, kind: descent, descent_rate_mach: 0.04}\n");
  ASSERT_EQ(s.mission.phases.size(), 3u);
  EXPECT_DOUBLE_EQ(s.mission.phases[0].yaw_rad, std::numbers::pi / 2.0);
  EXPECT_EQ(s.mission.phases[1].speed_m_s, 10.0);
  EXPECT_EQ(s.mission.phases[1].until.value, 1.0);
  EXPECT_DOUBLE_EQ(s.mission.phases[2].descent_rate_m_s, 0.04 * 340.29);
  EXPECT_EQ(s.mission.phases[2].until.kind, PhaseEnd::never);
}

TEST_F(MissionErrors, UnknownPhaseKeyKindAndRotorGetDidYouMean) {
  const auto found = summary(issues(
      "mission:\n  phases:\n"
      "    - {name: a, kind: hovr, until: {after_s: 1}}\n"
      "    - {name: b, kind: hover, stop_rotor: [FLU], until: {after_s: 1}}\n"
      "    - {name: c, kind: hover, stop_rotors: [FLX]}\n"));
  ASSERT_EQ(found.size(), 3u);
  EXPECT_EQ(found[0], "mission.phases[0].kind | one of [captive_trim, hover, descent, forward, turn] | 'hovr' | "
                      "did you mean 'hover'?");
  EXPECT_EQ(found[1].substr(0, 60), "mission.phases[1].stop_rotor | a known key | 'stop_rotor' | ");
  EXPECT_NE(found[1].find("did you mean 'stop_rotors'?"), std::string::npos) << found[1];
  EXPECT_EQ(found[2], "mission.phases[2].stop_rotors[0] | a rotor of the aircraft | 'FLX' | did you mean 'FLU'? "
                      "rotors: [FLU, FLL, FRU, FRL, RLU, RLL, RRU, RRL]");
}

TEST_F(MissionErrors, EndConditionsMustChainThePhases) {
  const auto found = issues(
      "mission:\n  phases:\n"
      "    - {name: a, kind: hover}\n"
      "    - {name: a, kind: hover, until: {after_s: 1, at_s: 2}}\n"
      "    - {name: c, kind: hover, until: {stable: {}}}\n");
  const auto s = summary(found);
  ASSERT_EQ(s.size(), 4u) << ::testing::PrintToString(s);
  EXPECT_EQ(s[0], "mission.phases[0] | an 'until:' end condition (only the last phase runs to the end) | "
                  "a phase without one | ");
  EXPECT_EQ(s[2], "mission.phases[1].until.at_s | only one of [after_s, at_s, stable, lift_balanced, speed_within_km_h, "
                  "speed_within_m_s, yaw_beyond_deg, yaw_beyond_rad] | 'after_s' and 'at_s' | ");
  EXPECT_EQ(s[1], "mission.phases[1] | a phase name used once | 'a' again | ");
  EXPECT_EQ(s[3], "mission.phases[2] | no 'until:' on the last phase (no phase follows it) | an end condition | ");
  EXPECT_EQ(found[0].line, 10);  // positions point at the phase
  EXPECT_EQ(found[0].column, 7);
}

TEST_F(MissionErrors, TargetsOfAnotherKindAreRejectedRatherThanIgnored) {
  const auto found = summary(issues(
      "mission:\n  phases:\n"
      "    - {name: a, kind: hover, speed_km_h: 60, until: {lift_balanced: {}}}\n"
      "    - {name: b, kind: descent}\n"));
  ASSERT_EQ(found.size(), 3u) << ::testing::PrintToString(found);
  EXPECT_EQ(found[0], "mission.phases[0].speed_km_h | a key of a hover phase | 'speed_km_h' | used by: forward, turn");
  EXPECT_EQ(found[1], "mission.phases[0].until.lift_balanced | lift_balanced only in a captive_trim phase | "
                      "it in a hover phase | ");
  EXPECT_EQ(found[2], "mission.phases[1] | exactly one of the keys [descent_rate_m_s, descent_rate_mach] | "
                      "none of them | ");
}

TEST_F(MissionErrors, TurnYawIsOneOfItsNamesAndOnlyForTurns) {
  const auto found = summary(issues(
      "mission:\n  phases:\n"
      "    - {name: a, kind: hover, turn_yaw: held, until: {after_s: 1}}\n"
      "    - {name: b, kind: turn, turn_yaw: coordinate}\n"));
  ASSERT_EQ(found.size(), 2u) << ::testing::PrintToString(found);
  EXPECT_EQ(found[0], "mission.phases[0].turn_yaw | a key of a hover phase | 'turn_yaw' | used by: turn");
  EXPECT_EQ(found[1], "mission.phases[1].turn_yaw | one of [held, free, coordinated] | 'coordinate' | "
                      "did you mean 'coordinated'?");
}

TEST_F(MissionErrors, PrescribedDofsNeedTheirRatesAndOnlyThey) {
  const auto found = summary(issues(
      "mission:\n  phases:\n"
      "    - {name: a, kind: captive_trim, dofs: {y: prescribed}, prescribed: {x: 1}, until: {after_s: 1}}\n"
      "    - {name: b, kind: hover}\n"
      "dynamics: {dofs: {y: prescribed}}\n"));
  ASSERT_EQ(found.size(), 3u) << ::testing::PrintToString(found);
  EXPECT_EQ(found[1], "mission.phases[0].prescribed.x | a rate only for a DOF that dofs marks prescribed | "
                      "a rate for 'x' | ");
  EXPECT_EQ(found[0], "mission.phases[0].prescribed.y | a value (required key) | no key 'prescribed.y' in this "
                      "mapping | dofs marks it prescribed (m/s or rad/s)");
  EXPECT_EQ(found[2], "dynamics.dofs.y | one of [free, fixed] | 'prescribed' | prescribed only in mission phases");
}

TEST_F(MissionErrors, AMissionNeedsAClosedLoopLawAndTheLawItsGains) {
  testing::TempDir d;
  auto found = summary(issues_of(d.write(
      "a.yaml", minimal_scenario_head() + "mission: {phases: [{name: a, kind: hover}]}\n")));
  ASSERT_EQ(found.size(), 1u);
  EXPECT_EQ(found[0], "mission.phases | a closed-loop control.law (octorotor_pd or tiltrotor) for a mission | "
                      "control.law open_loop | ");
  found = summary(issues_of(d.write(
      "b.yaml", minimal_scenario_head() + "control: {law: octorotor_pd, octorotor_pd: {roll: {kp: 1}, "
                                          "pitch: {kp: 1, kd: -1}}}\n")));
  ASSERT_EQ(found.size(), 6u) << ::testing::PrintToString(found);
  EXPECT_EQ(found[0], "control.octorotor_pd.yaw | a value (required key) | no key 'yaw' in this mapping | ");
  EXPECT_EQ(found[4], "control.octorotor_pd.roll.kd | a value (required key) | no key 'kd' in this mapping | ");
  EXPECT_EQ(found[5], "control.octorotor_pd.pitch.kd | a number >= 0 | '-1' | ");
}

}  // namespace
}  // namespace flightsim::scenario
