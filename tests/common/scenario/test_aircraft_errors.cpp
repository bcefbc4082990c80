// SPDX-License-Identifier: MIT
// Errors in the aircraft file are reported in that file, together with the scenario's.
#include <gtest/gtest.h>

#include "scenario/to_resolved_yaml.hpp"
#include "scenario_test_files.hpp"

namespace flightsim::scenario {
namespace {

using testing::issues_of;

// A valid aircraft whose line `replace_line` (1-based) can be swapped for a bad one.
std::string aircraft_text(int replace_line = 0, const std::string& with = {}) {
  const std::vector<std::string> lines = {
      "name: a",                                                                          // 1
      "kind: multicopter",                                                                // 2
      "reference_length_m: 1",                                                            // 3
      "size_m: [1, 1, 1]",                                                                // 4
      "mass_kg: 2",                                                                       // 5
      "inertia_kg_m2: [[1, 0, 0], [0, 1, 0], [0, 0, 1]]",                                 // 6
      "thrust_coefficient_n_per_rpm2: 1e-6",                                              // 7
      "torque_coefficient_nm_per_rpm2: 1e-8",                                             // 8
      "rotor_defaults: {blades: 2, root_chord_m: 0.02, tip_chord_m: 0.01, hover_rpm: 5000}",  // 9
      "rotors:",                                                                          // 10
      "  - {name: A, hub_m: [0.3, 0, 0], spin: 1, radius_m: 0.1}",                        // 11
      "  - {name: B, hub_m: [-0.3, 0, 0], spin: -1, radius_m: 0.1}",                      // 12
  };
  std::string text;
  for (std::size_t i = 0; i < lines.size(); ++i) text += (static_cast<int>(i) + 1 == replace_line ? with : lines[i]) + "\n";
  return text;
}

struct ScenarioAircraftErrors : ::testing::Test {
  testing::TempDir dir;
  std::filesystem::path aircraft_file = dir.path() / "a.yaml";
  std::filesystem::path scenario_file =
      dir.write("s.yaml", "name: t\naircraft: a.yaml\ntime: {dt_s: 0.01, steps: 1}\n");
  std::vector<Issue> issues(const std::string& text) {
    dir.write("a.yaml", text);
    return issues_of(scenario_file);
  }
  Issue at(int line, int column, std::string key, std::string expected, std::string found, std::string hint = {}) {
    return Issue{aircraft_file, line, column, std::move(key), std::move(expected), std::move(found), std::move(hint)};
  }
};

TEST_F(ScenarioAircraftErrors, ValidBaseLoads) {
  dir.write("a.yaml", aircraft_text());
  EXPECT_EQ(load_scenario(scenario_file).aircraft.rotors.size(), 2u);
}

TEST_F(ScenarioAircraftErrors, InertiaMustBeSymmetric) {
  const auto found = issues(aircraft_text(6, "inertia_kg_m2: [[1, 0.5, 0], [0, 1, 0], [0, 0, 1]]"));
  ASSERT_EQ(found.size(), 1u);
  EXPECT_EQ(found[0], at(6, 16, "inertia_kg_m2", "a symmetric matrix", "I[0][1] = 0.5 but I[1][0] = 0"));
}

TEST_F(ScenarioAircraftErrors, InertiaMustBePositiveDefinite) {
  const auto found = issues(aircraft_text(6, "inertia_kg_m2: [[1, 2, 0], [2, 1, 0], [0, 0, 1]]"));
  ASSERT_EQ(found.size(), 1u);
  EXPECT_EQ(found[0].key, "inertia_kg_m2");
  EXPECT_EQ(found[0].expected, "a positive definite matrix");
  EXPECT_EQ(found[0].found.substr(0, 19), "principal moments -");  // eigenvalues -1, 1, 3
}

TEST_F(ScenarioAircraftErrors, InertiaMustObeyTheTriangleInequality) {
  const auto found = issues(aircraft_text(6, "inertia_kg_m2: [[1, 0, 0], [0, 1, 0], [0, 0, 3]]"));
  ASSERT_EQ(found.size(), 1u);
  EXPECT_EQ(found[0], at(6, 16, "inertia_kg_m2", "principal moments with I1 + I2 >= I3 (a real mass distribution)",
                         "1 + 1 < 3"));
}

TEST_F(ScenarioAircraftErrors, InertiaMustBeThreeByThree) {
  const auto found = issues(aircraft_text(6, "inertia_kg_m2: [[1, 0], [0, 1]]"));
  ASSERT_EQ(found.size(), 1u);
  EXPECT_EQ(found[0], at(6, 16, "inertia_kg_m2",
                         "3 rows of 3 numbers [[Ixx, Ixy, Ixz], [Iyx, Iyy, Iyz], [Izx, Izy, Izz]]", "a sequence of 2"));
}

TEST_F(ScenarioAircraftErrors, RotorEntriesAreCheckedOneByOne) {
  auto text = aircraft_text(11, "  - {name: A, hub_m: [0.3, 0, 0], spin: 2, radius_m: 0.1, axis: [0, 0, 0]}");
  text += "  - {name: A, hub_m: [0, 0, 0.3], spin: 1, airfoil: clark_y, rootcutout: 0.1}\n";  // line 13
  const auto found = issues(text);
  ASSERT_EQ(found.size(), 6u);
  EXPECT_EQ(found[0], at(11, 41, "rotors[0].spin", "1 (counter-clockwise seen from the thrust side) or -1 (clockwise)",
                         "'2'"));
  EXPECT_EQ(found[1], at(11, 65, "rotors[0].axis", "a non-zero thrust axis", "a sequence of 3"));
  EXPECT_EQ(found[2], at(13, 5, "rotors[2].radius_m", "a value (required key)", "no key 'radius_m' in this mapping",
                         "give it here or in rotor_defaults"));
  EXPECT_EQ(found[3], at(13, 12, "rotors[2].name", "a rotor name not used before", "'A' again"));
  EXPECT_EQ(found[4], at(13, 53, "rotors[2].airfoil", "a NACA 4-digit airfoil such as 'naca0012'", "'clark_y'"));
  EXPECT_EQ(found[5].key, "rotors[2].rootcutout");
  EXPECT_EQ(found[5].hint.substr(0, 33), "did you mean 'root_cutout'? valid");
}

TEST_F(ScenarioAircraftErrors, NacelleTiltIsReadWithItsAxisNormalisedAndChecked) {
  dir.write("a.yaml", aircraft_text(11, "  - {name: A, hub_m: [0.3, 0, 0], spin: 1, radius_m: 0.1, "
                                        "tilt: {pivot_m: [0.2, -0.1, 0], axis: [0, 0, -2]}}"));
  const Aircraft a = load_scenario(scenario_file).aircraft;
  ASSERT_TRUE(a.rotors[0].tilt.has_value());
  EXPECT_EQ(a.rotors[0].tilt->pivot_m, (Vec3{0.2, -0.1, 0.0}));
  EXPECT_EQ(a.rotors[0].tilt->axis, (Vec3{0.0, 0.0, -1.0}));
  EXPECT_FALSE(a.rotors[1].tilt.has_value());
  const Scenario back = load_scenario(dir.write("r.yaml", to_resolved_yaml(load_scenario(scenario_file))));
  EXPECT_EQ(back.aircraft.rotors[0].tilt, a.rotors[0].tilt);  // written back by to_resolved_yaml
  const auto found = issues(aircraft_text(11, "  - {name: A, hub_m: [0.3, 0, 0], spin: 1, radius_m: 0.1, "
                                              "tilt: {axis: [0, 0, 0], pivot: [0, 0, 0]}}"));
  ASSERT_EQ(found.size(), 3u);
  EXPECT_EQ(found[0], at(11, 65, "rotors[0].tilt.pivot_m", "a value (required key)", "no key 'pivot_m' in this mapping"));
  EXPECT_EQ(found[1], at(11, 72, "rotors[0].tilt.axis", "a non-zero tilt axis", "a sequence of 3"));
  EXPECT_EQ(found[2].key, "rotors[0].tilt.pivot");  // unknown key, with the valid ones
  EXPECT_EQ(found[2].hint, "did you mean 'pivot_m'? valid keys: [pivot_m, axis]");
}

TEST_F(ScenarioAircraftErrors, AircraftNeedsRotorsAndItsRequiredKeys) {
  auto found = issues(aircraft_text(5, "# no mass"));
  ASSERT_EQ(found.size(), 1u);
  EXPECT_EQ(found[0], at(1, 1, "mass_kg", "a value (required key)", "no key 'mass_kg' in this mapping"));
  std::string text = aircraft_text();
  text = text.substr(0, text.find("rotors:")) + "rotors: []\n";
  found = issues(text);
  ASSERT_EQ(found.size(), 1u);
  EXPECT_EQ(found[0], at(10, 9, "rotors", "a non-empty sequence of rotors", "a sequence of 0"));
}

TEST_F(ScenarioAircraftErrors, EnumAndRangeErrorsInTheAircraftFile) {
  auto text = aircraft_text(2, "kind: tilt_rotor");
  const auto found = issues(text.replace(text.find("mass_kg: 2"), 10, "mass_kg: -2"));
  ASSERT_EQ(found.size(), 2u);
  EXPECT_EQ(found[0], at(2, 7, "kind", "one of [multicopter, tiltrotor]", "'tilt_rotor'", "did you mean 'tiltrotor'?"));
  EXPECT_EQ(found[1], at(5, 10, "mass_kg", "a number > 0", "'-2'"));
}

TEST_F(ScenarioAircraftErrors, SyntaxErrorInTheAircraftFileHasItsPosition) {
  const auto found = issues("name: a\nkind: [multicopter\n");
  ASSERT_EQ(found.size(), 1u);
  EXPECT_EQ(found[0].file, aircraft_file);
  EXPECT_GT(found[0].line, 1);
  EXPECT_EQ(found[0].expected, "well-formed YAML");
}

TEST_F(ScenarioAircraftErrors, ScenarioAndAircraftIssuesComeTogetherScenarioFirst) {
  dir.write("a.yaml", aircraft_text(3, "reference_length_m: 0"));
  scenario_file = dir.write("s.yaml", "name: t\naircraft: a.yaml\ntime: {dt_s: 0.01, steps: 0}\n");
  const auto found = issues_of(scenario_file);
  ASSERT_EQ(found.size(), 2u);
  EXPECT_EQ(found[0].file, scenario_file);
  EXPECT_EQ(found[0].key, "time.steps");
  EXPECT_EQ(found[1], at(3, 21, "reference_length_m", "a number > 0", "'0'"));
}

}  // namespace
}  // namespace flightsim::scenario
