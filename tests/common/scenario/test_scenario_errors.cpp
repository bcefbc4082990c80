// SPDX-License-Identifier: MIT
// Each class of scenario error: position (1-based line:column), key path, expected, found
// and hint; and all of them collected in one report.
#include <gtest/gtest.h>

#include "scenario_test_files.hpp"

namespace flightsim::scenario {
namespace {

using testing::issues_of;
using testing::minimal_scenario_head;

struct ScenarioErrors : ::testing::Test {
  testing::TempDir dir;
  std::filesystem::path file;
  std::vector<Issue> issues(const std::string& text) {
    file = dir.write("s.yaml", text);
    return issues_of(file);
  }
  Issue at(int line, int column, std::string key, std::string expected, std::string found, std::string hint = {}) {
    return Issue{file, line, column, std::move(key), std::move(expected), std::move(found), std::move(hint)};
  }
};

TEST_F(ScenarioErrors, UnknownKeyGetsDidYouMeanAndTheValidKeys) {
  const auto found = issues(minimal_scenario_head() + "control:\n  open_loop:\n    rmp: 1930\n");
  ASSERT_EQ(found.size(), 1u);
  EXPECT_EQ(found[0], at(6, 5, "control.open_loop.rmp", "a known key", "'rmp'",
                         "did you mean 'rpm'? valid keys: [rpm, rpm_per_rotor, tilt_deg, tilt_rad]"));
  EXPECT_EQ(format_issue(found[0]), file.string() +
                                        ":6:5: control.open_loop.rmp: expected a known key, found 'rmp'; "
                                        "did you mean 'rpm'? valid keys: [rpm, rpm_per_rotor, tilt_deg, tilt_rad]");
}

TEST_F(ScenarioErrors, UnknownKeyFarFromEveryValidKeyListsThemWithoutAGuess) {
  const auto found = issues(minimal_scenario_head() + "colour: red\n");
  ASSERT_EQ(found.size(), 1u);
  EXPECT_EQ(found[0], at(4, 1, "colour", "a known key", "'colour'",
                         "valid keys: [name, description, aircraft, time, solver, bus, initial, dynamics, control, "
                         "mission, wind, output, viewer, run]"));
}

TEST_F(ScenarioErrors, EnumListsTheValidValues) {
  const auto found = issues(minimal_scenario_head() + "solver:\n  model: eular\noutput: {log_level: verbose}\n");
  ASSERT_EQ(found.size(), 2u);
  EXPECT_EQ(found[0], at(5, 10, "solver.model", "one of [fixture, euler]", "'eular'", "did you mean 'euler'?"));
  EXPECT_EQ(found[1], at(6, 21, "output.log_level", "one of [trace, debug, info, warn, error]", "'verbose'"));
}

TEST_F(ScenarioErrors, MissingRequiredKeyIsReportedAtTheParentMapping) {
  auto found = issues("name: t\naircraft: " + testing::octorotor_file.string() + "\ntime:\n  steps: 10\n");
  ASSERT_EQ(found.size(), 1u);
  EXPECT_EQ(found[0], at(4, 3, "time.dt_s", "a value (required key)", "no key 'dt_s' in this mapping"));
  found = issues("time: {dt_s: 1, steps: 1}\n");
  ASSERT_EQ(found.size(), 2u);
  EXPECT_EQ(found[0], at(1, 1, "name", "a value (required key)", "no key 'name' in this mapping"));
  EXPECT_EQ(found[1], at(1, 1, "aircraft", "a value (required key)", "no key 'aircraft' in this mapping"));
}

TEST_F(ScenarioErrors, WrongTypeSaysWhatWasFound) {
  const auto found = issues(minimal_scenario_head() +
                            "solver: {ranks: two}\n"
                            "initial: {position_m: [0, 1]}\n"
                            "output: {record: \"true\"}\n"
                            "bus: {peer_timeout_s: \"10\"}\n"
                            "dynamics: {dofs: fixed}\n"
                            "wind:\n");
  ASSERT_EQ(found.size(), 6u);
  EXPECT_EQ(found[0], at(4, 17, "solver.ranks", "an integer in [1, 1048576]", "'two'"));
  EXPECT_EQ(found[1], at(5, 23, "initial.position_m", "a sequence of 3 numbers [x, y, z]", "a sequence of 2"));
  EXPECT_EQ(found[2], at(6, 18, "output.record", "true or false", "the text 'true'"));
  EXPECT_EQ(found[3], at(7, 23, "bus.peer_timeout_s", "a number > 0", "the text '10'"));
  EXPECT_EQ(found[4], at(8, 18, "dynamics.dofs", "a mapping", "'fixed'"));
  EXPECT_EQ(found[5], at(9, 1, "wind", "a mapping", "nothing"));  // an empty value: at its key
}

TEST_F(ScenarioErrors, NumbersOutOfRangeNameTheRange) {
  const auto found = issues("name: t\naircraft: " + testing::octorotor_file.string() +
                            "\ntime: {dt_s: -0.001, steps: 0}\n"
                            "solver: {ranks: 0}\n"
                            "bus: {domain_id: 300}\n"
                            "initial: {attitude_rad: {roll: 90}}\n"
                            "dynamics: {gravity_m_s2: .nan}\n");
  ASSERT_EQ(found.size(), 6u);
  EXPECT_EQ(found[0], at(3, 14, "time.dt_s", "a number > 0", "'-0.001'"));
  EXPECT_EQ(found[1], at(3, 29, "time.steps", "an integer >= 1", "'0'"));
  EXPECT_EQ(found[2], at(4, 17, "solver.ranks", "an integer in [1, 1048576]", "'0'"));
  EXPECT_EQ(found[3], at(5, 18, "bus.domain_id", "an integer in [0, 232]", "'300'"));
  EXPECT_EQ(found[4], at(6, 32, "initial.attitude_rad.roll", "a number in [-6.283185307179586, 6.283185307179586]",
                         "'90'"));
  EXPECT_EQ(found[5], at(7, 26, "dynamics.gravity_m_s2", "a finite number", "'.nan'"));
}

TEST_F(ScenarioErrors, YamlSyntaxErrorHasItsPosition) {
  auto found = issues("name: t\ntime: {dt_s: 0.002, steps: 10\nsolver: {}\n");
  ASSERT_EQ(found.size(), 1u);
  EXPECT_EQ(found[0], at(3, 7, "", "well-formed YAML", "end of map flow not found"));
  EXPECT_EQ(format_issue(found[0]), file.string() + ":3:7: expected well-formed YAML, found end of map flow not found");
  found = issues("name: t\ntime:\n\tdt_s: 1\n");
  ASSERT_EQ(found.size(), 1u);
  EXPECT_EQ(found[0].line, 3);  // the tab-indented line
  EXPECT_EQ(found[0].expected, "well-formed YAML");
  EXPECT_FALSE(found[0].found.empty());
}

TEST_F(ScenarioErrors, MissingAircraftFileIsReportedAtTheAircraftKey) {
  const auto found = issues("name: t\naircraft: no_such_aircraft.yaml\ntime: {dt_s: 1, steps: 1}\n");
  ASSERT_EQ(found.size(), 1u);
  EXPECT_EQ(found[0], at(2, 11, "aircraft", "a readable aircraft file (relative to this scenario)",
                         "'no_such_aircraft.yaml' -> " + (dir.path() / "no_such_aircraft.yaml").string() +
                             ": No such file or directory"));
}

TEST_F(ScenarioErrors, MissingScenarioFileHasNoPosition) {
  const auto missing = dir.path() / "absent.yaml";
  const auto found = issues_of(missing);
  ASSERT_EQ(found.size(), 1u);
  EXPECT_EQ(found[0].line, 0);
  EXPECT_EQ(format_issue(found[0]), missing.string() + ": expected a readable scenario file, found No such file or directory");
}

TEST_F(ScenarioErrors, SeveralErrorsAreReportedTogetherInFileOrder) {
  const auto text = "name: t\naircraft: " + testing::octorotor_file.string() +
                    "\ntime: {dt_s: 0, duration_s: 1}\n"
                    "solver: {model: eular, rank: 2}\n"
                    "wind: {velocity_m_s: [0, 0], speed_km_h: 3}\n";
  file = dir.write("s.yaml", text);
  try {
    (void)load_scenario(file);
    FAIL() << "loaded";
  } catch (const ScenarioError& e) {
    const auto& found = e.issues();
    ASSERT_EQ(found.size(), 5u);
    EXPECT_EQ(found[0], at(3, 14, "time.dt_s", "a number > 0", "'0'"));
    EXPECT_EQ(found[1], at(4, 17, "solver.model", "one of [fixture, euler]", "'eular'", "did you mean 'euler'?"));
    EXPECT_EQ(found[2], at(4, 24, "solver.rank", "a known key", "'rank'",
                           "did you mean 'ranks'? valid keys: [model, ranks, rotor_model, fixture, euler, actuator_disk, resolved]"));
    EXPECT_EQ(found[3], at(5, 22, "wind.velocity_m_s", "a sequence of 3 numbers [x, y, z]", "a sequence of 2"));
    EXPECT_EQ(found[4], at(5, 30, "wind.speed_km_h",
                           "only one of [velocity_m_s, velocity_km_h, speed_m_s, speed_km_h]",
                           "'velocity_m_s' and 'speed_km_h'"));
    // what(): one line per issue, in the same order.
    std::string expected;
    for (const Issue& issue : found) {
      if (!expected.empty()) expected += '\n';
      expected += format_issue(issue);
    }
    EXPECT_EQ(std::string(e.what()), expected);
  }
}

TEST_F(ScenarioErrors, TimeNeedsExactlyOneOfStepsAndDuration) {
  auto found = issues("name: t\naircraft: " + testing::octorotor_file.string() + "\ntime: {dt_s: 1, steps: 2, duration_s: 2}\n");
  ASSERT_EQ(found.size(), 1u);
  EXPECT_EQ(found[0], at(3, 27, "time.duration_s", "only one of [steps, duration_s]", "'steps' and 'duration_s'"));
  found = issues("name: t\naircraft: " + testing::octorotor_file.string() + "\ntime: {dt_s: 1}\n");
  ASSERT_EQ(found.size(), 1u);
  EXPECT_EQ(found[0], at(3, 7, "time", "exactly one of the keys [steps, duration_s]", "none of them"));
  found = issues("name: t\naircraft: " + testing::octorotor_file.string() + "\ntime: {dt_s: 0.003, duration_s: 1}\n");
  ASSERT_EQ(found.size(), 1u);
  EXPECT_EQ(found[0], at(3, 33, "time.duration_s", "a whole multiple of time.dt_s (0.003)", "'1' = 333.3333333333333 steps"));
}

TEST_F(ScenarioErrors, RepeatedKeyIsAnError) {
  const auto found = issues(minimal_scenario_head() + "solver: {ranks: 2}\nsolver: {ranks: 3}\n");
  ASSERT_EQ(found.size(), 1u);
  EXPECT_EQ(found[0], at(5, 1, "solver", "each key once", "it again (first at line 4)"));
}

TEST_F(ScenarioErrors, PerRotorRpmMustNameARotorOfTheAircraft) {
  const auto found = issues(minimal_scenario_head() + "control: {open_loop: {rpm_per_rotor: {FLU: 0, FLX: 0}}}\n");
  ASSERT_EQ(found.size(), 1u);
  EXPECT_EQ(found[0], at(4, 47, "control.open_loop.rpm_per_rotor.FLX", "a rotor of the aircraft", "'FLX'",
                         "did you mean 'FLU'? rotors: [FLU, FLL, FRU, FRL, RLU, RLL, RRU, RRL]"));
}

TEST_F(ScenarioErrors, ControlLawMustSuitTheAircraftKind) {
  const auto found = issues(minimal_scenario_head() + "control: {law: tiltrotor}\n");
  ASSERT_EQ(found.size(), 2u);
  // A closed-loop law needs its gains section too.
  EXPECT_EQ(found[0], at(4, 10, "control.tiltrotor", "a value (required key)", "no key 'tiltrotor' in this mapping"));
  EXPECT_EQ(found[1], at(4, 16, "control.law", "a control law for a multicopter aircraft", "'tiltrotor'"));
}

TEST_F(ScenarioErrors, RpmLimitsAreOrderedAndBindOpenLoopCommands) {
  auto found = issues(minimal_scenario_head() + "control: {rpm_min: 100, rpm_max: 50, open_loop: {rpm: 3500}}\n");
  ASSERT_EQ(found.size(), 1u);  // no range check against limits that are wrong themselves
  EXPECT_EQ(found[0], at(4, 34, "control.rpm_max", "a number > rpm_min (100)", "'50'"));
  found = issues(minimal_scenario_head() + "control: {rpm_max: 3000, open_loop: {rpm: 3500}}\n");
  ASSERT_EQ(found.size(), 1u);
  EXPECT_EQ(found[0], at(4, 43, "control.open_loop.rpm", "a number in [0, 3000]", "'3500'"));
  // Without limits, any rpm goes (reverse rotation included).
  EXPECT_NO_THROW((void)load_scenario(dir.write(
      "ok.yaml", minimal_scenario_head() + "control: {rpm_limited: false, open_loop: {rpm: -3500}}\n")));
}

TEST_F(ScenarioErrors, WindHeadingOnlyWithASpeed) {
  const auto found = issues(minimal_scenario_head() + "wind: {velocity_m_s: [1, 0, 0], from_heading_deg: 10}\n");
  ASSERT_EQ(found.size(), 1u);
  EXPECT_EQ(found[0], at(4, 33, "wind.from_heading_deg", "from_heading_deg only with speed_m_s or speed_km_h",
                         "it with a velocity vector"));
}

TEST_F(ScenarioErrors, DocumentMustBeANonEmptyMapping) {
  auto found = issues("");
  ASSERT_EQ(found.size(), 1u);
  EXPECT_EQ(found[0], at(1, 1, "", "a mapping", "nothing"));
  found = issues("- a\n- b\n");
  ASSERT_EQ(found.size(), 1u);
  EXPECT_EQ(found[0], at(1, 1, "", "a mapping", "a sequence of 2"));
}

}  // namespace
}  // namespace flightsim::scenario
