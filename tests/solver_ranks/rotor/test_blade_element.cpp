// SPDX-License-Identifier: MIT
// Polar tables and blade-element section loads (issue 5).
#include "rotor/blade_element.hpp"
#include "rotor/polar_file.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <numbers>

namespace fs = flightsim::solver;

namespace {

constexpr double deg = std::numbers::pi / 180.0;

const fs::AirfoilPolar& naca0012() {
  static const fs::AirfoilPolar p = fs::read_polar_csv(FLIGHTSIM_SOURCE_DIR "/configs/airfoils/naca0012.csv");
  return p;
}

std::string error_of(const std::string& text) {
  const auto file = std::filesystem::temp_directory_path() / "flightsim_bad_polar.csv";
  std::ofstream(file) << text;
  try {
    (void)fs::read_polar_csv(file);
  } catch (const fs::PolarError& e) {
    return e.what();
  }
  return "no error";
}

}  // namespace

TEST(AirfoilPolar, Naca0012TableCoversTheCircleAndInterpolates) {
  const fs::AirfoilPolar& p = naca0012();
  ASSERT_EQ(p.alpha_rad.size(), 361u);
  EXPECT_NEAR(p.at(0.0).cl, 0.0, 1e-12);
  EXPECT_NEAR(p.at(10 * deg).cl, 5.73 * 10 * deg, 1e-5);       // the attached lift slope
  EXPECT_NEAR(p.at(10.5 * deg).cl, 0.5 * (p.at(10 * deg).cl + p.at(11 * deg).cl), 1e-12);
  EXPECT_NEAR(p.at(370 * deg).cl, p.at(10 * deg).cl, 1e-12);   // wrapped
  EXPECT_NEAR(p.at(-10 * deg).cl, -p.at(10 * deg).cl, 1e-12);  // symmetric section
  EXPECT_GT(p.at(90 * deg).cd, 1.5);                            // broadside
  EXPECT_LT(p.at(14 * deg).cl, p.at(12 * deg).cl);              // stalled
}

TEST(AirfoilPolar, BadFilesNameTheLineAndWhatWasExpected) {
  EXPECT_NE(error_of("alpha,cl,cd\n").find(":1: expected the header \"alpha_deg,cl,cd\""), std::string::npos);
  EXPECT_NE(error_of("# c\nalpha_deg,cl,cd\n-180,0,0.02\n10,0.1\n").find(":4: expected three numbers"), std::string::npos);
  EXPECT_NE(error_of("alpha_deg,cl,cd\n-180,0,0.02\n-180,0,0.02\n").find(":3: expected alpha_deg increasing"),
            std::string::npos);
  EXPECT_NE(error_of("alpha_deg,cl,cd\n-180,0,0.02\n170,0,0.02\n").find("expected alpha_deg from -180 to 180"),
            std::string::npos);
  EXPECT_NE(error_of("alpha_deg,cl,cd\n-180,0,-1\n").find("expected cd >= 0"), std::string::npos);
  try {
    (void)fs::find_polar_file("nosuch", "/tmp/aircraft/a.yaml", {"/tmp/x"});
    FAIL();
  } catch (const fs::PolarError& e) {
    EXPECT_NE(std::string(e.what()).find("/tmp/airfoils/nosuch.csv, /tmp/x/nosuch.csv"), std::string::npos) << e.what();
  }
}

TEST(BladeElement, HoverSectionLiftsAndResistsTheRotation) {
  const fs::SectionLoad s = fs::section_load(1.0, 0.5, 0.03, 8 * deg, 0.1, naca0012());
  EXPECT_NEAR(s.phi, std::atan2(0.03, 0.5), 1e-15);
  EXPECT_NEAR(s.alpha, 8 * deg - s.phi, 1e-15);
  const fs::SectionCoefficients c = naca0012().at(s.alpha);
  const double q = 0.5 * (0.25 + 0.0009) * 0.1, u = std::hypot(0.5, 0.03);
  EXPECT_NEAR(s.axial, q * (c.cl * 0.5 - c.cd * 0.03) / u, 1e-15);
  EXPECT_NEAR(s.tangential, -q * (c.cl * 0.03 + c.cd * 0.5) / u, 1e-15);
  EXPECT_GT(s.axial, 0.0);
  EXPECT_LT(s.tangential, 0.0);
}

TEST(BladeElement, ReversedRotationPushesTheOtherWayAndStillAirGivesNothing) {
  const fs::SectionLoad fwd = fs::section_load(1.0, 0.5, 0.0, 8 * deg, 0.1, naca0012());
  const fs::SectionLoad rev = fs::section_load(1.0, -0.5, 0.0, 8 * deg, 0.1, naca0012());
  EXPECT_GT(fwd.axial, 0.0);
  EXPECT_LT(rev.axial, 0.0);                   // the octorotor study's Fig. 14: negative thrust
  EXPECT_GT(rev.tangential, 0.0);              // drag still resists the (reversed) motion
  EXPECT_NEAR(std::abs(rev.alpha), 172 * deg, 1e-12);  // trailing edge first
  const fs::SectionLoad zero = fs::section_load(1.0, 0.0, 0.0, 8 * deg, 0.1, naca0012());
  EXPECT_EQ(zero.axial, 0.0);
  EXPECT_EQ(zero.tangential, 0.0);
}

TEST(BladeElement, PrandtlTipLossVanishesAtTheTip) {
  EXPECT_NEAR(fs::prandtl_tip_loss(3, 0.5, 0.1), 1.0, 1e-6);
  EXPECT_LT(fs::prandtl_tip_loss(3, 0.98, 0.1), 0.6);
  EXPECT_GT(fs::prandtl_tip_loss(3, 0.98, 0.1), 0.0);
  EXPECT_EQ(fs::prandtl_tip_loss(3, 0.9, 0.0), 1.0);  // no inflow: undefined, no loss
}
