// SPDX-License-Identifier: MIT
// The zone tree's fourth level (issue 20, DESIGN §4 body -> tilt -> spin -> pitch): each blade
// of a resolved rotor in its own pitch zone, turned about its pitch axis by
// theta(psi) = theta0 + theta1c cos psi + theta1s sin psi behind its own sliding interface.
// The mesh (meshgen) holds one zone per blade; each blade's pitch, measured on the moved mesh
// as the chord line of a section at 0.75 R, follows the law to 0.01 deg; a uniform stream stays
// uniform to round-off while the blades pitch (GCL and interfaces); colliding zones are refused.
#include "assembly/sliding_interface.hpp"
#include "mesh/gmsh_reader.hpp"
#include "mesh_naming/blade_axes.hpp"
#include "mesh_naming/naming.hpp"
#include "motion/grid_geometry.hpp"
#include "motion/spinning_rotors.hpp"
#include "pitch_rotor_mesh.hpp"
#include "time/flow_solver.hpp"

#include <meshgen/aircraft_file.hpp>
#include <meshgen/geometry_error.hpp>
#include <meshgen/inspect_mesh.hpp>
#include <meshgen/mesh_request.hpp>

#include "support/flow_checks.hpp"

#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

namespace fs = flightsim::solver;
namespace ft = flightsim::solver::testing;
namespace mg = flightsim::meshgen;

namespace {

constexpr double deg = std::numbers::pi / 180.0;

struct Meshed {
  std::filesystem::path file;
  fs::Mesh mesh;
};

const Meshed& meshed() {
  static const Meshed m = [] {
    Meshed out;
    out.file = std::filesystem::temp_directory_path() / ("blade_pitch_" + std::to_string(::getpid()) + ".msh");
    ft::write_pitch_rotor_mesh(out.file);
    out.mesh = fs::load_gmsh_mesh(out.file);
    return out;
  }();
  return m;
}

const flightsim::Vec3 hub{0.3, 0.2, -0.1}, axis{0.0, 1.0, 0.0};
constexpr int spin = -1;
constexpr double R = 0.8;

flightsim::Vec3 pitch_axis(int k) {
  const auto e = flightsim::mesh_naming::blade_pitch_axis({0.0, 1.0, 0.0}, k, 3);
  return {e[0], e[1], e[2]};
}

std::size_t zone_index(const fs::Mesh& mesh, const std::string& name) {
  const auto it = std::find(mesh.zones.begin(), mesh.zones.end(), name);
  EXPECT_NE(it, mesh.zones.end()) << name;
  return static_cast<std::size_t>(it - mesh.zones.begin());
}

// Blade k's azimuth at rest, measured as the actuator disk does: 0 aft (-x), growing with the
// rotation (spin -1 about +y turns -x towards -z).
double azimuth_at_rest(int k) {
  const flightsim::Vec3 e = pitch_axis(k), e1{-1.0, 0.0, 0.0}, e2 = flightsim::cross(axis, e1);
  return std::atan2(spin * flightsim::dot(e, e2), flightsim::dot(e, e1));
}

// Blade k's pitch at 0.75 R on the placed mesh: its walls cut by the plane normal to the pitch
// axis (in the rotor zone's frame), the chord the two section points farthest apart, the pitch
// its angle from the blade's direction of motion towards the thrust axis.
double measured_pitch(const fs::Mesh& mesh, const fs::GridGeometry& geo, const fs::RigidPose& rotor_pose, int k) {
  const fs::Rotation rot = fs::rotation_of(rotor_pose.attitude);
  auto in_rotor_frame = [&](fs::NodeIdx v) {  // R^T (x - T)
    const flightsim::Vec3 d = flightsim::Vec3{geo.nodes.x[v], geo.nodes.y[v], geo.nodes.z[v]} - rotor_pose.translation;
    return flightsim::Vec3{rot.r0.x * d.x + rot.r1.x * d.y + rot.r2.x * d.z, rot.r0.y * d.x + rot.r1.y * d.y + rot.r2.y * d.z,
                    rot.r0.z * d.x + rot.r1.z * d.y + rot.r2.z * d.z};
  };
  const flightsim::Vec3 e = pitch_axis(k), t = static_cast<double>(spin) * flightsim::cross(axis, e);
  const double s0 = flightsim::dot(hub, e) + 0.75 * R;
  std::vector<flightsim::Vec3> cut;
  for (const fs::Patch& p : mesh.patches) {
    if (p.name != flightsim::mesh_naming::pitched_blade_wall_name("T", k)) continue;
    for (fs::FaceIdx f = p.begin; f < p.end; ++f) {
      const std::uint32_t b = mesh.faces.node_offset[f], n = mesh.faces.node_offset[f + 1] - b;
      for (std::uint32_t q = 0; q < n; ++q) {
        const flightsim::Vec3 a = in_rotor_frame(mesh.faces.nodes[b + q]), c = in_rotor_frame(mesh.faces.nodes[b + (q + 1) % n]);
        const double da = flightsim::dot(a, e) - s0, dc = flightsim::dot(c, e) - s0;
        if ((da < 0.0) != (dc < 0.0)) cut.push_back(a + (da / (da - dc)) * (c - a));
      }
    }
  }
  EXPECT_GT(cut.size(), 10u) << "blade " << k;
  double best = 0.0;
  flightsim::Vec3 le{}, te{};
  for (const flightsim::Vec3& p : cut)
    for (const flightsim::Vec3& q : cut)
      if (const double d = flightsim::norm(p - q); d > best) best = d, le = p, te = q;
  if (flightsim::dot(le - te, t) < 0.0) std::swap(le, te);
  return std::atan2(flightsim::dot(le - te, axis), flightsim::dot(le - te, t));
}

}  // namespace

TEST(BladePitch, MeshHasAPitchZonePerBladeInsideTheRotorZone) {
  const Meshed& m = meshed();
  const mg::MeshInventory inv = mg::inspect_mesh(m.file);
  for (const std::string& issue : inv.issues) ADD_FAILURE() << issue;
  EXPECT_EQ(inv.interface_pairs, 4u);
  std::printf("%u cells; zones", m.mesh.n_cells());
  for (const mg::ZoneInfo& z : inv.zones) std::printf(" %s %zu", z.name.c_str(), z.cells);
  std::printf("\n");
  ASSERT_EQ(m.mesh.zones.size(), 5u);
  std::vector<std::string> pairs;
  for (const fs::InterfacePatches& p : fs::find_interface_patches(m.mesh))
    pairs.push_back(p.name + ":" + m.mesh.zones[p.inner_zone] + ">" + m.mesh.zones[p.outer_zone]);
  std::sort(pairs.begin(), pairs.end());
  EXPECT_EQ(pairs, (std::vector<std::string>{"T:rotor_T>body", "pitch_T_0:pitch_T_0>rotor_T", "pitch_T_1:pitch_T_1>rotor_T",
                                             "pitch_T_2:pitch_T_2>rotor_T"}));
}

// Without a command the blades keep the pitch they were meshed at, 10.3 deg at 0.75 R (the
// section's chord line, to the facets' resolution).
TEST(BladePitch, BladesHoldTheirMeshedPitchUntilCommanded) {
  const fs::Mesh& mesh = meshed().mesh;
  fs::SpinningRotors rotors(mesh, ft::pitch_rotor_turns());
  rotors.turn(std::vector<double>{0.7}, 1.0);
  const std::vector<fs::RigidPose> at(rotors.poses({}).begin(), rotors.poses({}).end());
  fs::GridGeometry geo = fs::make_static_geometry(mesh);
  fs::place_zones_at_poses(mesh, at, geo);
  const fs::RigidPose& rotor = at[zone_index(mesh, "rotor_T")];
  EXPECT_NEAR(fs::relative_turn(fs::RigidPose{}, rotor, axis), spin * 0.7, 1e-15);
  for (int k = 0; k < 3; ++k) {
    const fs::RigidPose& blade = at[zone_index(mesh, flightsim::mesh_naming::pitch_zone_name("T", k))];
    EXPECT_NEAR(fs::relative_turn(rotor, blade, pitch_axis(k)), 0.0, 1e-15);
    EXPECT_NEAR(measured_pitch(mesh, geo, rotor, k), 10.3 * deg, 0.1 * deg) << "blade " << k;
  }
}

// Collective 4, 10.3 and 16 deg, then cyclic (3 deg cos psi, -2 deg sin psi) at four rotor
// angles: each blade's pitch change on the mesh is the law's at its azimuth to 0.01 deg (the
// section turns rigidly with its zone, so the chord line's discretisation error cancels).
TEST(BladePitch, EachBladesPitchMeasuredOnTheMeshFollowsTheLaw) {
  const fs::Mesh& mesh = meshed().mesh;
  fs::GridGeometry rest = fs::make_static_geometry(mesh);
  double at_rest[3];
  for (int k = 0; k < 3; ++k) at_rest[k] = measured_pitch(mesh, rest, fs::RigidPose{}, k);
  const fs::RigidPose body{{0.5, -1.0, 0.2}, fs::axis_angle({0.2, 1.0, -0.4}, 0.3)};
  struct Case {
    double turn, collective, lateral, longitudinal;
  };
  const Case cases[] = {{0.0, 4.0, 0, 0},    {0.0, 10.3, 0, 0},  {0.0, 16.0, 0, 0},   {0.4, 10.0, 3, -2},
                        {1.9, 10.0, 3, -2},  {3.3, 10.0, 3, -2}, {5.1, 10.0, 3, -2}};
  double worst = 0.0;
  for (const Case& c : cases) {
    fs::SpinningRotors rotors(mesh, ft::pitch_rotor_turns());
    rotors.turn(std::vector<double>{c.turn}, 1.0);
    const fs::SpinningRotors::PitchCommand law{c.collective * deg, c.lateral * deg, c.longitudinal * deg};
    rotors.set_pitch(std::span(&law, 1));
    const std::vector<fs::RigidPose> at(rotors.poses(body).begin(), rotors.poses(body).end());
    fs::GridGeometry geo = fs::make_static_geometry(mesh);
    fs::place_zones_at_poses(mesh, at, geo);
    for (int k = 0; k < 3; ++k) {
      const double psi = azimuth_at_rest(k) + c.turn;
      EXPECT_NEAR(std::remainder(rotors.blade_azimuth(0, static_cast<std::size_t>(k)) - psi, 2.0 * std::numbers::pi), 0.0, 1e-12);
      const double want = law.collective + law.lateral * std::cos(psi) + law.longitudinal * std::sin(psi);
      const double change = measured_pitch(mesh, geo, at[zone_index(mesh, "rotor_T")], k) - at_rest[k];
      worst = std::max(worst, std::abs(change - (want - 10.3 * deg)));
      EXPECT_NEAR(change, want - 10.3 * deg, 0.01 * deg) << "turn " << c.turn << " blade " << k;
    }
  }
  std::printf("pitch change on the mesh vs the law: worst %.2e deg over %zu cases x 3 blades\n", worst / deg,
              std::size(cases));
}

// Ghost states on the pitch interfaces sample the other side where each face is now: a field
// that varies in space, the rotor turned by 0.9 rad and the blades pitched by a law with
// 30 deg of cyclic. Told a collective 30 deg off, the cyclic a quarter turn late or the reverse
// pitch, the ghosts are far off: the check tells a wrong pitch angle, azimuth or sense.
TEST(BladePitch, GhostStatesSampleTheOtherSideWhereTheFaceIsNow) {
  const fs::Mesh& mesh = meshed().mesh;
  fs::SlidingInterfaces si(mesh, ft::pitch_rotor_axes(), false);
  auto field = [](double x, double y, double z) { return 1.0 + 0.1 * std::sin(9.0 * x + 7.0 * y + 8.0 * z); };
  const fs::SpinningRotors::PitchCommand law{10.0 * deg, 30.0 * deg, 0.0};
  auto ghost_error = [&](const fs::SpinningRotors::PitchCommand& told) {
    fs::SpinningRotors rotors(mesh, ft::pitch_rotor_turns());
    rotors.turn(std::vector<double>{0.9}, 1.0);
    rotors.set_pitch(std::span(&law, 1));
    const std::vector<fs::RigidPose> at(rotors.poses({}).begin(), rotors.poses({}).end());
    fs::GridGeometry geo = fs::make_static_geometry(mesh);
    fs::place_zones_at_poses(mesh, at, geo);
    fs::PrimitiveField prim(mesh.n_cells());
    for (fs::CellIdx i = 0; i < mesh.n_cells(); ++i)
      prim.q[i] = {field(geo.cx[i], geo.cy[i], geo.cz[i]), 0.0, 0.0, 0.0, 1.0 / 1.4};
    rotors.set_pitch(std::span(&told, 1));
    si.update(rotors.poses({}), geo);
    std::vector<fs::Primitive> ghost(mesh.n_faces() - mesh.faces.n_interior);
    si.fill_ghosts(geo, prim, nullptr, ghost);
    return fs::testing::mean_ghost_error(mesh, geo, ghost, field, "pitch");
  };
  const double right = ghost_error(law), off = ghost_error({40.0 * deg, 30.0 * deg, 0.0});
  const double late = ghost_error({10.0 * deg, 0.0, 30.0 * deg});
  const double reversed = ghost_error({2.0 * 10.3 * deg - 10.0 * deg, -30.0 * deg, 0.0});
  std::printf("pitch interfaces' ghosts vs the field at the face (amplitude 0.1): mean %.4f; told 30 deg off %.4f; "
              "told the cyclic a quarter turn late %.4f; told the reverse pitch %.4f\n",
              right, off, late, reversed);
  EXPECT_LT(right, 0.02);
  EXPECT_GT(off, 2.0 * right);
  EXPECT_GT(late, 2.0 * right);
  EXPECT_GT(reversed, 2.0 * right);
}

// A uniform stream through all four interfaces while the rotor makes a full turn, the
// collective sweeps from 10.3 to 18 deg and back to 6 and a cyclic of 4 deg comes on: every cell
// keeps the free stream to round-off. The blades' walls are taken as far field here, so that
// only the moving grid and the interfaces could disturb the stream.
TEST(BladePitch, UniformStreamStaysUniformWhileTheBladesPitch) {
  fs::Mesh mesh = meshed().mesh;
  for (fs::Patch& p : mesh.patches)
    if (p.kind == fs::BoundaryKind::wall) p.kind = fs::BoundaryKind::farfield;
  const fs::Primitive wind{1.0, 0.2, -0.05, 0.1, 1.0 / 1.4};
  fs::FlowSolver solver(mesh, fs::SchemeParams{}, fs::DualTimeParams{.cfl = 2.0, .max_inner = 2, .tolerance = 1e-30},
                        fs::BoundaryData{wind});
  solver.set_interfaces(ft::pitch_rotor_axes(), false);
  fs::SpinningRotors rotors(mesh, ft::pitch_rotor_turns());
  const int steps = 16;
  const double omega = 0.5, dt = 2.0 * std::numbers::pi / omega / steps;
  solver.set_zone_poses(rotors.poses(fs::RigidPose{}));
  solver.set_state([&](double, double, double) { return wind; });
  for (int n = 1; n <= steps; ++n) {
    const double s = static_cast<double>(n) / steps;
    const double collective = s < 0.5 ? 10.3 + 2.0 * s * 7.7 : 18.0 - 2.0 * (s - 0.5) * 12.0;
    const fs::SpinningRotors::PitchCommand law{collective * deg, (s > 0.25 ? 4.0 : 0.0) * deg, -2.0 * s * deg};
    rotors.set_pitch(std::span(&law, 1));
    rotors.turn(std::vector<double>{omega}, dt);
    (void)solver.advance_zones(dt, rotors.poses(fs::RigidPose{}));
  }
  const double worst = fs::testing::max_deviation_from(solver, wind);
  std::printf("uniform stream after a turn with the blades pitching (%d steps): max deviation %.3e\n", steps, worst);
  EXPECT_LT(worst, 1e-12);
}

// Pitch cylinders of neighbouring blades are disjoint only when s_min tan(pi / N) exceeds
// their radius: six wide blades with a small cutout would collide at the root.
TEST(BladePitch, PitchZonesThatWouldCollideAreRefusedNamingTheClearance) {
  flightsim::scenario::RotorSpec r = ft::pitch_rotor();
  r.name = "W", r.blades = 6, r.root_chord_m = 0.2;
  try {
    (void)mg::rotor_zone_spec(r, {.resolved = true, .pitch_zones = true});
    ADD_FAILURE() << "no error";
  } catch (const mg::GeometryError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("rotor 'W'"), std::string::npos) << what;
    EXPECT_NE(what.find("clearance"), std::string::npos) << what;
  }
  EXPECT_NO_THROW((void)mg::rotor_zone_spec(ft::pitch_rotor(), {.resolved = true, .pitch_zones = true}));
}

// The SD-03 octorotor's coaxial pairs (0.3 m apart) leave no room for pitch zones (radius 9 cm
// each side, and the body zone's gap between them): refused, naming the key that turns them off.
TEST(BladePitch, CoaxialRotorsTooCloseForPitchZonesAreRefusedNamingTheKey) {
  const auto aircraft = mg::load_aircraft_file(FLIGHTSIM_SOURCE_DIR "/configs/aircraft/sd03_octorotor.yaml");
  try {
    (void)mg::aircraft_mesh_request(aircraft, mg::Preset::coarse, {.resolved = true, .pitch_zones = true});
    ADD_FAILURE() << "no error";
  } catch (const mg::GeometryError& e) {
    EXPECT_NE(std::string(e.what()).find("solver.resolved.blade_pitch: false"), std::string::npos) << e.what();
  }
  EXPECT_NO_THROW((void)mg::aircraft_mesh_request(aircraft, mg::Preset::coarse, {.resolved = true}));
}

// A mesh whose blades have pitch zones is refused without the blade count (the zones would be
// left behind), and a rotor the mesh has no pitch zones for is named.
TEST(BladePitch, PitchZonesWithoutTheRotorsBladesAreNamed) {
  const fs::Mesh& mesh = meshed().mesh;
  std::vector<fs::RotorTurn> turns = ft::pitch_rotor_turns();
  turns[0].pitch.reset();
  EXPECT_THROW(fs::SpinningRotors(mesh, turns), fs::MeshError);
  turns[0].pitch = fs::BladePitch{4, 0.0};
  try {
    const fs::SpinningRotors rotors(mesh, turns);
    ADD_FAILURE() << "no error";
  } catch (const fs::MeshError& e) {
    EXPECT_NE(std::string(e.what()).find("pitch_T_3"), std::string::npos) << e.what();
  }
}
