// SPDX-License-Identifier: MIT
// The scenario's `output:` lattice for the viewer: placed where the file says, or the default
// cube of side 1.5 L centred 0.25 L below the CG, filled in from the aircraft; kept by the
// resolved text; bad spacing refused.
#include <gtest/gtest.h>

#include "scenario/to_resolved_yaml.hpp"
#include "scenario_test_files.hpp"

namespace flightsim::scenario {
namespace {

using testing::issues_of;
using testing::minimal_scenario_head;

TEST(OutputSection, FieldLatticeDefaultsToTheCubeBelowTheAircraft) {
  testing::TempDir dir;
  const Scenario s = load_scenario(dir.write("s.yaml", minimal_scenario_head() + "output:\n  field_every: 5\n  field_dims: [31, 16, 61]\n"));
  const double L = s.aircraft.reference_length_m;
  ASSERT_GT(L, 0.0);
  EXPECT_DOUBLE_EQ(s.output.field_origin_m[0], -0.75 * L);
  EXPECT_DOUBLE_EQ(s.output.field_origin_m[1], -1.0 * L);
  EXPECT_DOUBLE_EQ(s.output.field_origin_m[2], -0.75 * L);
  EXPECT_DOUBLE_EQ(s.output.field_spacing_m[0], 1.5 * L / 30);
  EXPECT_DOUBLE_EQ(s.output.field_spacing_m[1], 1.5 * L / 15);
  EXPECT_DOUBLE_EQ(s.output.field_spacing_m[2], 1.5 * L / 60);
  EXPECT_EQ(load_scenario(dir.write("r.yaml", to_resolved_yaml(s))).output, s.output);
}

TEST(OutputSection, FieldLatticeWhereTheFileSays) {
  testing::TempDir dir;
  const Scenario s = load_scenario(dir.write("s.yaml", minimal_scenario_head() +
                                                           "output:\n  field_every: 2\n  field_dims: [8, 4, 8]\n"
                                                           "  field_origin_m: [-3, -6, -2.5]\n  field_spacing_m: [0.5, 0.25, 0.75]\n"));
  EXPECT_EQ(s.output.field_origin_m, (flightsim::Vec3{-3.0, -6.0, -2.5}));
  EXPECT_EQ(s.output.field_spacing_m, (flightsim::Vec3{0.5, 0.25, 0.75}));
  EXPECT_EQ(load_scenario(dir.write("r.yaml", to_resolved_yaml(s))).output, s.output);
}

TEST(OutputSection, FieldPlanesAreReadAndRoundTrip) {
  testing::TempDir dir;
  const Scenario s = load_scenario(dir.write("s.yaml", minimal_scenario_head() +
                                                           "output:\n  field_every: 5\n  field_planes:\n"
                                                           "    - {normal: z, offset_m: -1.2, dims: [160, 120]}\n"
                                                           "    - {normal: x, offset_m: 0}\n"));
  ASSERT_EQ(s.output.field_planes.size(), 2u);
  EXPECT_EQ(s.output.field_planes[0], (FieldPlane{2, -1.2, {160, 120}}));
  EXPECT_EQ(s.output.field_planes[1], (FieldPlane{0, 0.0, {128, 128}}));
  EXPECT_EQ(load_scenario(dir.write("r.yaml", to_resolved_yaml(s))).output, s.output);
}

TEST(OutputSection, BadFieldPlanesNameWhatIsWrong) {
  testing::TempDir dir;
  const auto found = issues_of(dir.write("s.yaml", minimal_scenario_head() +
                                                       "output:\n  field_planes:\n    - {normal: w, offset_m: 0}\n"
                                                       "    - {normal: y, dims: [1, 40]}\n"));
  ASSERT_EQ(found.size(), 3u);
  EXPECT_EQ(found[0].expected, "one of x, y, z");
  EXPECT_NE(found[1].key.find("offset_m"), std::string::npos) << found[1].key;
  EXPECT_EQ(found[2].expected, "two whole numbers from 2 to 4096");
}

TEST(OutputSection, NonPositiveSpacingIsRefusedWithItsKey) {
  testing::TempDir dir;
  const auto found = issues_of(dir.write("s.yaml", minimal_scenario_head() + "output:\n  field_spacing_m: [0.5, 0, 0.5]\n"));
  ASSERT_EQ(found.size(), 1u);
  EXPECT_NE(found[0].key.find("output.field_spacing_m"), std::string::npos) << found[0].key;
}

}  // namespace
}  // namespace flightsim::scenario
