// SPDX-License-Identifier: MIT
// The zone tree's middle level (issue 4, DESIGN §4 body -> tilt -> spin): a bladeless rotor
// zone inside its nacelle's tilt zone, the two meshed apart from the body zone by meshgen
// (three zones, two sliding interfaces). The rotor spins about its own axis while the nacelle
// tilts it about a spanwise line away from its hub, so both interfaces slide at once.
#include "assembly/sliding_interface.hpp"
#include "mesh/gmsh_reader.hpp"
#include "mesh/mesh_builder.hpp"
#include "motion/spinning_rotors.hpp"
#include "time/flow_solver.hpp"

#include <meshgen/generate.hpp>
#include <meshgen/geometry_error.hpp>
#include <meshgen/inspect_mesh.hpp>
#include <meshgen/mesh_request.hpp>

#include "support/flow_checks.hpp"

#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <numbers>

namespace fs = flightsim::solver;
namespace mg = flightsim::meshgen;

namespace {

// Rotor T: hub 0.6 m ahead of the pivot line (the z axis through the origin, turning the
// thrust forwards for a positive tilt), thrust axis up.
const flightsim::Vec3 hub{0.6, 0.1, 0.0}, axis{0.0, 1.0, 0.0}, pivot{0.0, 0.0, 0.0}, tilt_axis{0.0, 0.0, -1.0};

flightsim::scenario::RotorSpec tilting_rotor() {
  flightsim::scenario::RotorSpec r;
  r.name = "T", r.hub_m = {hub.x, hub.y, hub.z}, r.axis = {axis.x, axis.y, axis.z}, r.spin = 1;
  r.radius_m = 0.5, r.blades = 3, r.root_chord_m = 0.08, r.tip_chord_m = 0.08, r.root_cutout = 0.2, r.hover_rpm = 1000;
  r.tilt = flightsim::scenario::NacelleTilt{{pivot.x, pivot.y, pivot.z}, {tilt_axis.x, tilt_axis.y, tilt_axis.z}};
  return r;
}

struct Meshed {
  std::filesystem::path file;
  mg::MeshStats stats;
  fs::RawMesh raw;
};

// Meshed once for the file (about 2 s).
const Meshed& meshed() {
  static const Meshed m = [] {
    Meshed out;
    out.file = std::filesystem::temp_directory_path() / ("tilting_zone_" + std::to_string(::getpid()) + ".msh");
    mg::MeshRequest req = mg::single_rotor_mesh_request(tilting_rotor(), mg::Preset::coarse, {.resolved = false});
    req.sizes = {.body_m = 0.0, .blade_m = 0.0, .interface_m = 0.14, .far_m = 1.2, .growth = 0.4, .disk_layers = 2,
                 .far_field_radius_m = 4.0};
    out.stats = mg::generate_mesh(req, out.file);
    out.raw = fs::read_gmsh_file(out.file);
    return out;
  }();
  return m;
}

std::vector<fs::RotorTurn> turns() {
  fs::RotorTurn t{"T", hub, axis, 1, 0.0};
  t.tilt = fs::TiltLine{pivot, tilt_axis};
  return {t};
}

std::vector<fs::InterfaceAxis> axes() { return {{"T", hub, axis}, {"tilt_T", pivot, tilt_axis}}; }

}  // namespace

TEST(TiltingZone, MeshHasTheNacelleBetweenTheRotorAndTheBody) {
  const Meshed& m = meshed();
  const mg::MeshInventory inv = mg::inspect_mesh(m.file);
  for (const std::string& issue : inv.issues) ADD_FAILURE() << issue;
  EXPECT_EQ(inv.interface_pairs, 2u);
  const fs::Mesh mesh = fs::build_mesh(m.raw);
  ASSERT_EQ(mesh.zones.size(), 3u);
  EXPECT_EQ(mesh.zones[0], "body");
  std::printf("%u cells in zones", mesh.n_cells());
  for (const mg::ZoneCells& z : m.stats.zones) std::printf(" %s %zu", z.zone.c_str(), z.cells);
  std::printf("\n");
  for (const fs::InterfacePatches& p : fs::find_interface_patches(mesh)) {
    const std::string inner = mesh.zones[p.inner_zone], outer = mesh.zones[p.outer_zone];
    if (p.name == "T") EXPECT_EQ(inner + ">" + outer, "rotor_T>tilt_T");
    else EXPECT_EQ(p.name + ":" + inner + ">" + outer, "tilt_T:tilt_T>body");
  }
}

// Poses compose down the tree: the nacelle turns about its line, the rotor about its own axis
// carried by the nacelle; each interface sees only its own zone's turn.
TEST(TiltingZone, PosesComposeBodyTiltSpin) {
  const fs::Mesh mesh = fs::build_mesh(meshed().raw);
  fs::SpinningRotors rotors(mesh, turns());
  const fs::RigidPose body{{1.0, -2.0, 0.5}, fs::axis_angle({0.3, 1.0, 0.2}, 0.4)};
  const double spin = 0.9, tilt = 0.7;
  rotors.turn(std::vector<double>{spin}, 1.0);
  rotors.set_tilt(std::vector<double>{tilt});
  const auto poses = rotors.poses(body);
  const fs::RigidPose& nacelle = poses[2];
  const fs::RigidPose& rotor = poses[1];
  EXPECT_EQ(mesh.zones[2], "tilt_T");
  EXPECT_NEAR(fs::relative_turn(body, nacelle, tilt_axis), tilt, 1e-14);
  EXPECT_NEAR(fs::relative_turn(nacelle, rotor, axis), spin, 1e-14);
  // The hub, tilted forwards by 0.7 rad about the pivot, then placed by the body.
  const auto [hub_now, axis_now] = rotors.hub_and_axis(0);
  EXPECT_NEAR(axis_now.x, std::sin(tilt), 1e-15);
  EXPECT_NEAR(axis_now.y, std::cos(tilt), 1e-15);
  const flightsim::Vec3 expect_hub{hub.x * std::cos(tilt) + hub.y * std::sin(tilt), -hub.x * std::sin(tilt) + hub.y * std::cos(tilt), 0.0};
  EXPECT_LT(flightsim::norm(hub_now - expect_hub), 1e-15);
  const flightsim::Vec3 world = rotor.translation + fs::apply(fs::rotation_of(rotor.attitude), hub);
  const flightsim::Vec3 want = body.translation + fs::apply(fs::rotation_of(body.attitude), expect_hub);
  EXPECT_LT(flightsim::norm(world - want), 1e-14);
}

// Ghost states sample the other side where each face is now, on both interfaces at once: a
// field that varies in space, the rotor turned by 0.5 rad and the nacelle tilted by 0.8 rad.
// Told a tilt 0.3 rad off, the faces' ghosts are far off: the check tells a wrong angle or sense.
TEST(TiltingZone, GhostStatesSampleTheOtherSideWhereTheFaceIsNow) {
  const fs::Mesh mesh = fs::build_mesh(meshed().raw);
  fs::SlidingInterfaces si(mesh, axes(), false);
  auto field = [](double x, double y, double z) { return 1.0 + 0.1 * std::sin(2.0 * x + 1.5 * y + z); };
  auto ghost_error = [&](double told_tilt) {
    fs::SpinningRotors rotors(mesh, turns());
    rotors.turn(std::vector<double>{0.5}, 1.0);
    rotors.set_tilt(std::vector<double>{0.8});
    const std::vector<fs::RigidPose> at(rotors.poses({}).begin(), rotors.poses({}).end());
    fs::GridGeometry geo = fs::make_static_geometry(mesh);
    fs::place_zones_at_poses(mesh, at, geo);
    fs::PrimitiveField prim(mesh.n_cells());
    for (fs::CellIdx i = 0; i < mesh.n_cells(); ++i)
      prim.q[i] = {field(geo.cx[i], geo.cy[i], geo.cz[i]), 0.0, 0.0, 0.0, 1.0 / 1.4};
    rotors.set_tilt(std::vector<double>{told_tilt});
    si.update(rotors.poses({}), geo);
    std::vector<fs::Primitive> ghost(mesh.n_faces() - mesh.faces.n_interior);
    si.fill_ghosts(geo, prim, nullptr, ghost);
    return fs::testing::mean_ghost_error(mesh, geo, ghost, field);
  };
  const double right = ghost_error(0.8), wrong = ghost_error(1.1), reversed = ghost_error(-0.8);
  std::printf("ghost vs field at the face (amplitude 0.1): mean %.4f; told 0.3 rad off %.4f; told -0.8 %.4f\n", right,
              wrong, reversed);
  EXPECT_LT(right, 0.02);
  EXPECT_GT(wrong, 3.0 * right);
  EXPECT_GT(reversed, 3.0 * right);
}

// A uniform flow through both interfaces while the rotor makes a full turn and the nacelle
// tilts from 0 to 60 degrees: every cell keeps the free stream to round-off.
TEST(TiltingZone, UniformFlowStaysUniformWhileTheNacelleTilts) {
  const fs::Mesh mesh = fs::build_mesh(meshed().raw);
  const fs::GasParams gas{};
  const fs::Primitive wind{1.0, 0.2, -0.05, 0.1, 1.0 / gas.gamma};
  fs::FlowSolver solver(mesh, fs::SchemeParams{}, fs::DualTimeParams{.cfl = 2.0, .max_inner = 3, .tolerance = 1e-30},
                        fs::BoundaryData{wind});
  solver.set_interfaces(axes(), false);
  fs::SpinningRotors rotors(mesh, turns());
  const int steps = 24;
  const double omega = 0.3 / 0.55, dt = 2.0 * std::numbers::pi / omega / steps, full_tilt = std::numbers::pi / 3.0;
  solver.set_zone_poses(rotors.poses(fs::RigidPose{}));
  solver.set_state([&](double, double, double) { return wind; });
  for (int n = 1; n <= steps; ++n) {
    rotors.turn(std::vector<double>{omega}, dt);
    rotors.set_tilt(std::vector<double>{full_tilt * n / steps});
    (void)solver.advance_zones(dt, rotors.poses(fs::RigidPose{}));
  }
  const double worst = fs::testing::max_deviation_from(solver, wind);
  std::printf("uniform flow after a turn of the rotor and 60 degrees of tilt (%d steps): max deviation %.3e\n", steps, worst);
  EXPECT_LT(worst, 1e-12);
}

TEST(TiltingZone, ARotorWithoutItsNacelleZoneIsNamed) {
  fs::RotorTurn t{"T", hub, axis, 1, 0.0};
  t.tilt = fs::TiltLine{pivot, tilt_axis};
  t.name = "U";
  try {
    const fs::SpinningRotors rotors(fs::build_mesh(meshed().raw), std::vector<fs::RotorTurn>{t});
    ADD_FAILURE() << "no error";
  } catch (const fs::MeshError& e) {
    EXPECT_NE(std::string(e.what()).find("rotor_U"), std::string::npos) << e.what();
  }
  // Interfaces without the nacelle's axis are refused.
  const fs::Mesh mesh = fs::build_mesh(meshed().raw);
  EXPECT_THROW(fs::SlidingInterfaces(mesh, std::vector<fs::InterfaceAxis>{axes()[0]}, false), fs::MeshError);
}

// A nacelle whose tilt zone would cut the airframe is refused before meshing: the V-22-like
// tiltrotor's wing runs under its proprotors, inside any cylinder about a spanwise line that
// holds a proprotor at every tilt.
TEST(TiltingZone, ATiltZoneThroughTheWingIsRefused) {
  flightsim::scenario::Aircraft ac;
  ac.name = "tilt test", ac.kind = flightsim::scenario::AircraftKind::tiltrotor, ac.reference_length_m = 17.48;
  ac.size_m = {17.48, 6.73, 25.78};
  for (const double side : {-1.0, 1.0}) {
    flightsim::scenario::RotorSpec r = tilting_rotor();
    r.name = side < 0 ? "left" : "right", r.hub_m = {0.0, 3.4, side * 7.09}, r.radius_m = 5.8, r.spin = side < 0 ? 1 : -1;
    r.root_chord_m = 0.8, r.tip_chord_m = 0.5, r.root_cutout = 0.12;
    r.tilt = flightsim::scenario::NacelleTilt{{0.0, 2.2, side * 7.09}, {0.0, 0.0, -1.0}};
    ac.rotors.push_back(r);
  }
  const mg::MeshRequest req = mg::aircraft_mesh_request(ac, mg::Preset::coarse, {.resolved = false});
  const auto file = std::filesystem::temp_directory_path() / ("tilt_wing_" + std::to_string(::getpid()) + ".msh");
  try {
    (void)mg::generate_mesh(req, file);
    ADD_FAILURE() << "meshed";
  } catch (const mg::GeometryError& e) {
    std::printf("refused: %s\n", e.what());
    EXPECT_NE(std::string(e.what()).find("tilt"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(std::filesystem::exists(file));
}
