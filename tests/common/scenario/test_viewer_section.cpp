// SPDX-License-Identifier: MIT
// The scenario's `viewer:` section: values read, defaults the viewer's own, errors with the
// choices, and a round trip through the resolved text.
#include <gtest/gtest.h>

#include "scenario/to_resolved_yaml.hpp"
#include "scenario_test_files.hpp"

namespace flightsim::scenario {
namespace {

using testing::issues_of;
using testing::minimal_scenario_head;

TEST(ViewerSection, ValuesAreReadAndRoundTrip) {
  testing::TempDir dir;
  const auto file = dir.write("s.yaml", minimal_scenario_head() +
                                            "viewer:\n  width: 640\n  camera: side\n"
                                            "  iso_surfaces:\n    - {quantity: speed, value: 12, colour_by: p, colour_range: [0.7, 0.72]}\n"
                                            "  plane: {normal: x, offset_m: -1.2, colour_range: [0, 30], vector_stride: 0}\n");
  const Scenario s = load_scenario(file);
  EXPECT_EQ(s.viewer.width, 640);
  EXPECT_EQ(s.viewer.height, 720);  // the viewer's default
  EXPECT_EQ(s.viewer.camera, "side");
  ASSERT_EQ(s.viewer.iso_surfaces.size(), 1u);
  EXPECT_EQ(s.viewer.iso_surfaces[0].quantity, "speed");
  EXPECT_EQ(s.viewer.iso_surfaces[0].value, 12.0);
  EXPECT_EQ(s.viewer.iso_surfaces[0].colour_range, (std::array<double, 2>{0.7, 0.72}));
  EXPECT_EQ(s.viewer.iso_surfaces[0].opacity, 1.0);
  EXPECT_EQ(s.viewer.plane.normal, "x");
  EXPECT_EQ(s.viewer.plane.offset_m, -1.2);
  EXPECT_EQ(s.viewer.plane.vector_stride, 0);
  const auto again = dir.write("r.yaml", to_resolved_yaml(s));
  EXPECT_EQ(load_scenario(again).viewer, s.viewer);
}

TEST(ViewerSection, DefaultsAreTheStudiesIsoValues) {
  const ViewerSettings v;
  ASSERT_EQ(v.iso_surfaces.size(), 2u);
  EXPECT_EQ(v.iso_surfaces[0].quantity, "q_criterion");
  EXPECT_EQ(v.iso_surfaces[0].value, 0.01);
  EXPECT_EQ(v.iso_surfaces[1].value, 25.0);
}

TEST(ViewerSection, BadValuesNameTheChoices) {
  testing::TempDir dir;
  const auto file = dir.write("s.yaml", minimal_scenario_head() +
                                            "viewer:\n  camera: behind\n"
                                            "  iso_surfaces:\n    - {quantity: vorticity, value: 1}\n    - {value: 2}\n"
                                            "  plane: {colour_range: [5, 1]}\n");
  const auto found = issues_of(file);
  ASSERT_EQ(found.size(), 4u);
  EXPECT_EQ(found[0].key, "viewer.camera");
  EXPECT_EQ(found[0].expected, "one of chase, side, top");
  EXPECT_EQ(found[1].expected, "one of speed, u, v, w, p, q_criterion");
  EXPECT_EQ(found[1].found, "'vorticity'");
  EXPECT_NE(found[2].key.find("quantity"), std::string::npos) << found[2].key;
  EXPECT_EQ(found[3].expected, "min < max");
}

}  // namespace
}  // namespace flightsim::scenario
