// SPDX-License-Identifier: MIT
// Blade geometry as numbers: NACA sections, chord and pitch laws, section placement and the
// sign conventions of rotor_geometry.hpp.
#include <meshgen/geometry_error.hpp>
#include <meshgen/mesh_request.hpp>
#include <meshgen/naming.hpp>
#include <meshgen/rotor_geometry.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace mg = flightsim::meshgen;

namespace {
constexpr double deg = std::numbers::pi / 180.0;

mg::BladeSpec sd03_blade() {
  return {.blades = 3, .radius_m = 0.8, .root_chord_m = 0.1, .tip_chord_m = 0.05, .root_cutout = 0.15,
          .twist_rad = -10.0 * deg, .collective_rad = 10.3 * deg, .section = mg::parse_naca4("naca0012")};
}
}  // namespace

TEST(MeshgenNaca4, ParsesDigitsAndRejectsOthers) {
  EXPECT_EQ(mg::parse_naca4("naca0012"), (mg::Naca4{0.0, 0.0, 0.12}));
  EXPECT_EQ(mg::parse_naca4("NACA 2412"), (mg::Naca4{0.02, 0.4, 0.12}));
  EXPECT_THROW((void)mg::parse_naca4("naca23012"), mg::GeometryError);
  EXPECT_THROW((void)mg::parse_naca4("clark-y"), mg::GeometryError);
  EXPECT_THROW((void)mg::parse_naca4("naca0000"), mg::GeometryError);
}

TEST(MeshgenNaca4, ThicknessAndAreaMatchClosedForms) {
  // Maximum half thickness t/2 at x = 0.3 (to the 4-digit polynomial's 0.1 % accuracy); closed TE.
  EXPECT_NEAR(mg::naca4_half_thickness(0.12, 0.3), 0.06, 0.06 * 2e-3);
  EXPECT_NEAR(mg::naca4_half_thickness(0.12, 1.0), 0.0, 1e-15);
  // Area 2 ∫ y_t dx = 10 t (0.2969·2/3 - 0.1260/2 - 0.3516/3 + 0.2843/4 - 0.1036/5) = 0.680883 t.
  const double exact = 10.0 * 0.12 * (0.2969 * 2.0 / 3.0 - 0.1260 / 2.0 - 0.3516 / 3.0 + 0.2843 / 4.0 - 0.1036 / 5.0);
  EXPECT_NEAR(mg::naca4_area(mg::parse_naca4("naca0012")), exact, exact * 1e-6);
  // Camber moves material but keeps the area to first order in m.
  EXPECT_NEAR(mg::naca4_area(mg::parse_naca4("naca4412")), exact, exact * 1e-2);
}

TEST(MeshgenRotorGeometry, ChordAndPitchLawsHitTheirDefinitions) {
  const mg::BladeSpec b = sd03_blade();
  EXPECT_NEAR(mg::chord_at(b, 0.15 * 0.8), 0.10, 1e-15);
  EXPECT_NEAR(mg::chord_at(b, 0.8), 0.05, 1e-15);
  EXPECT_NEAR(mg::pitch_at(b, 0.75 * 0.8), 10.3 * deg, 1e-15);
  EXPECT_NEAR(mg::pitch_at(b, 0.8) - mg::pitch_at(b, 0.12), -10.0 * deg, 1e-15);
}

TEST(MeshgenRotorGeometry, SectionsSitOnTheRadialLineWithLeadingEdgeForward) {
  const mg::BladeSpec b = sd03_blade();
  for (const int spin : {1, -1}) {
    const mg::RotorFrame f = mg::rotor_frame({1.2, 0.75, -1.2}, {0.0, 2.0, 0.0}, spin);
    EXPECT_NEAR(flightsim::dot(flightsim::cross(f.e1, f.e2), f.axis), 1.0, 1e-15);
    for (int k = 0; k < 3; ++k) {
      const double r = 0.6;
      const flightsim::Vec3 er = mg::blade_radial(f, b, k), t = mg::blade_tangent(f, b, k);
      const flightsim::Vec3 qc = mg::blade_point(f, b, k, r, {0.25, 0.0});  // pitch axis
      EXPECT_NEAR(flightsim::norm(qc - (f.hub + r * er)), 0.0, 1e-14);
      const flightsim::Vec3 le = mg::blade_point(f, b, k, r, {0.0, 0.0}), te = mg::blade_point(f, b, k, r, {1.0, 0.0});
      const flightsim::Vec3 d = le - te;
      EXPECT_NEAR(flightsim::norm(d), mg::chord_at(b, r), 1e-14);
      EXPECT_NEAR(std::atan2(flightsim::dot(d, f.axis), flightsim::dot(d, t)), mg::pitch_at(b, r), 1e-13);
      EXPECT_NEAR(flightsim::dot(d, er), 0.0, 1e-14);
      // The blade moves towards its leading edge: ω × r with ω = spin Ω axis.
      const flightsim::Vec3 v = static_cast<double>(spin) * flightsim::cross(f.axis, er);
      EXPECT_GT(flightsim::dot(v, d), 0.0);
    }
  }
}

TEST(MeshgenRotorGeometry, BladeVolumeIsSectionAreaTimesIntegralOfChordSquared) {
  const mg::BladeSpec b = sd03_blade();
  // Midpoint rule on ∫ A0 c(r)² dr, 10^4 strips.
  double v = 0.0;
  const double r0 = 0.12, r1 = 0.8, n = 10000;
  for (int i = 0; i < n; ++i) {
    const double c = mg::chord_at(b, r0 + (r1 - r0) * (i + 0.5) / n);
    v += c * c * (r1 - r0) / n;
  }
  EXPECT_NEAR(mg::blade_volume(b), mg::naca4_area(b.section) * v, 1e-9 * mg::blade_volume(b));
}

TEST(MeshgenRequest, CoaxialZonesAreThinnedToLeaveAGap) {
  flightsim::scenario::Aircraft a;
  a.name = "pair";
  a.kind = flightsim::scenario::AircraftKind::multicopter;
  a.reference_length_m = 4.0;
  a.size_m = {4.0, 2.0, 4.0};
  flightsim::scenario::RotorSpec r{.name = "U", .hub_m = {1.2, 0.75, -1.2}, .axis = {0, 1, 0}, .spin = 1,
                                   .radius_m = 0.8, .blades = 3, .root_chord_m = 0.1, .tip_chord_m = 0.05,
                                   .root_cutout = 0.15, .twist_rad = -10 * deg, .collective_rad = 10.3 * deg,
                                   .airfoil = "naca0012", .hover_rpm = 1930};
  a.rotors.push_back(r);
  a.rotors.push_back(r);
  a.rotors[1].name[0] = 'L';  // not `= "L"`: GCC 12 warns falsely (-Wrestrict) on that assignment
  a.rotors[1].hub_m[1] = 0.45, a.rotors[1].spin = -1;
  r = a.rotors[1];
  const mg::MeshRequest q = mg::aircraft_mesh_request(a, mg::Preset::coarse, {.resolved = true});
  const auto& up = q.rotors[0];
  const auto& lo = q.rotors[1];
  const double gap = (up.hub_m[1] - up.zone_half_height_m) - (lo.hub_m[1] + lo.zone_half_height_m);
  EXPECT_GT(gap, 0.1);
  // Blades (and hub) stay inside with clearance.
  EXPECT_GT(up.zone_half_height_m, mg::blade_axial_extent(up.blade, 0.12, 0.8) + 0.01);
  EXPECT_GT(up.zone_half_height_m, up.hub_half_height_m + 0.01);
  r.hub_m[1] = 0.70;  // 5 cm apart: cannot hold two blade sets
  a.rotors[1] = r;
  EXPECT_THROW((void)mg::aircraft_mesh_request(a, mg::Preset::coarse, {.resolved = true}), mg::GeometryError);
}

TEST(MeshgenNaming, ParsesEveryRoleOfTheContract) {
  EXPECT_EQ(mg::parse_surface_group("farfield").role, mg::GroupRole::farfield);
  EXPECT_EQ(mg::parse_surface_group("wall_body").role, mg::GroupRole::body_wall);
  const auto w = mg::parse_surface_group("wall_FLU");
  EXPECT_EQ(w.role, mg::GroupRole::rotor_wall);
  EXPECT_EQ(w.rotor, "FLU");
  const auto i = mg::parse_surface_group(mg::interface_inner_name("my_rotor"));
  EXPECT_EQ(i.role, mg::GroupRole::interface_inner);
  EXPECT_EQ(i.rotor, "my_rotor");
  EXPECT_EQ(mg::parse_surface_group("interface_left_outer").role, mg::GroupRole::interface_outer);
  EXPECT_EQ(mg::parse_surface_group("interface_left").role, mg::GroupRole::unknown);
  EXPECT_EQ(mg::rotor_of_zone("rotor_RRL").value(), "RRL");
  EXPECT_FALSE(mg::rotor_of_zone("body").has_value());
}
