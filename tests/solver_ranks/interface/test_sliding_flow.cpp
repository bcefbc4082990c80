// SPDX-License-Identifier: MIT
// Zones turning behind sliding interfaces in the flow solver (issue 4), on the two-zone case of
// two_zone_mesh.hpp.
#include "assembly/sliding_interface.hpp"
#include "mesh/gmsh_reader.hpp"
#include "mesh/mesh_builder.hpp"
#include "motion/grid_geometry.hpp"
#include "time/flow_solver.hpp"
#include "two_zone_mesh.hpp"

#include "support/flow_checks.hpp"

#include <gtest/gtest.h>


#include <cmath>
#include <cstdio>
#include <numbers>

namespace fs = flightsim::solver;

namespace {

// Built once for the whole file (about 1 s of meshing).
const fs::RawMesh& raw_two_zones() { return fs::testing::two_zone_raw_mesh(); }

std::vector<fs::InterfaceAxis> axes() { return fs::testing::two_zone_axes(); }
std::vector<fs::RigidPose> poses(const fs::Mesh& mesh, double t, double omega) {
  return fs::testing::two_zone_poses(mesh, t, omega);
}

}  // namespace

TEST(SlidingFlow, ZonePosesComposeAndTheirTurnIsRecovered) {
  const fs::RigidPose body{{0.3, -1.0, 2.0}, fs::axis_angle({0.2, 1.0, -0.4}, 0.7)};
  const flightsim::Vec3 hub{1.0, 0.5, -0.2}, axis{0.0, 0.6, 0.8};
  for (const double phi : {0.0, 0.3, -2.5, 3.1}) {
    const fs::RigidPose zone = fs::turned_about(body, hub, axis, phi);
    EXPECT_NEAR(fs::relative_turn(body, zone, axis), phi, 1e-14);
    // The hub and the axis stay where the body puts them.
    const flightsim::Vec3 h = zone.translation + fs::apply(fs::rotation_of(zone.attitude), hub);
    const flightsim::Vec3 hb = body.translation + fs::apply(fs::rotation_of(body.attitude), hub);
    EXPECT_LT(flightsim::norm(h - hb), 1e-14);
  }
}

TEST(SlidingFlow, MeshHasZonesAndInterfacePairs) {
  const fs::Mesh mesh = fs::build_mesh(raw_two_zones());
  ASSERT_EQ(mesh.zones.size(), 3u);
  const auto pairs = fs::find_interface_patches(mesh);
  ASSERT_EQ(pairs.size(), 2u);
  for (const auto& p : pairs) {
    EXPECT_EQ(mesh.zones[p.inner_zone], "rotor_" + p.name);
    EXPECT_EQ(mesh.zones[p.outer_zone], "body");
  }
  for (const fs::ZoneIdx z : mesh.node_zone) EXPECT_NE(z, fs::shared_zone_node);  // sliding: no shared node
  fs::SlidingInterfaces si(mesh, axes(), false);
  si.update(poses(mesh, 0.0, 1.0), fs::make_static_geometry(mesh));
  std::printf("%u cells, %zu zones, %zu overlap pieces at rest\n", mesh.n_cells(), mesh.zones.size(), si.pieces());
  EXPECT_THROW(fs::SlidingInterfaces(mesh, std::vector<fs::InterfaceAxis>{axes()[0]}, false), fs::MeshError);
}

// Ghost states sample the other side where the face is now: a field that varies round the
// axes, at a turn of 0.8 rad. With the right turn a face's ghost is within O(h) of the field
// at its centroid; told a wrong turn (0.3 rad off) the same faces are far off: the check can
// tell a wrong direction or angle.
TEST(SlidingFlow, GhostStatesSampleTheOtherSideWhereTheFaceIsNow) {
  const fs::Mesh mesh = fs::build_mesh(raw_two_zones());
  fs::SlidingInterfaces si(mesh, axes(), false);
  auto field = [](double x, double, double z) { return 1.0 + 0.1 * std::sin(3.0 * x + 2.0 * z); };
  auto ghost_error = [&](double told_turn) {
    const auto at = poses(mesh, 0.8, 1.0);
    fs::GridGeometry geo = fs::make_static_geometry(mesh);
    fs::place_zones_at_poses(mesh, at, geo);
    fs::PrimitiveField prim(mesh.n_cells());
    for (fs::CellIdx i = 0; i < mesh.n_cells(); ++i)
      prim.q[i] = {field(geo.cx[i], geo.cy[i], geo.cz[i]), 0.0, 0.0, 0.0, 1.0 / 1.4};
    si.update(poses(mesh, told_turn, 1.0), geo);
    std::vector<fs::Primitive> ghost(mesh.n_faces() - mesh.faces.n_interior);
    si.fill_ghosts(geo, prim, nullptr, ghost);
    double worst = 0.0, mean = 0.0;
    std::size_t n = 0;
    for (const fs::Patch& p : mesh.patches)
      if (p.kind == fs::BoundaryKind::interface)
        for (fs::FaceIdx f = p.begin; f < p.end; ++f, ++n) {
          const double e = std::abs(ghost[f - mesh.faces.n_interior].rho - field(geo.fx[f], geo.fy[f], geo.fz[f]));
          worst = std::max(worst, e), mean += e;
        }
    return std::pair{worst, mean / static_cast<double>(n)};
  };
  const auto [worst, mean] = ghost_error(0.8);
  const auto [worst_off, mean_off] = ghost_error(1.1);
  std::printf("ghost vs field at the face (amplitude 0.1): mean %.4f, worst %.4f; told a turn 0.3 rad off: mean %.4f\n",
              mean, worst, mean_off);
  EXPECT_LT(mean, 0.02);
  EXPECT_LT(worst, 0.06);
  EXPECT_GT(mean_off, 3.0 * mean);
}

// A uniform flow through both turning zones over a full revolution of each: every cell keeps
// the free stream to round-off (each face's flux sees the same state on both sides, and every
// cell's space-time control volume closes, whatever its zone's motion).
namespace {

double uniform_flow_deviation(bool conservative) {
  const fs::Mesh mesh = fs::build_mesh(raw_two_zones());
  const fs::GasParams gas{};
  const fs::Primitive wind{1.0, 0.25, -0.1, 0.15, 1.0 / gas.gamma};
  fs::FlowSolver solver(mesh, fs::SchemeParams{}, fs::DualTimeParams{.cfl = 2.0, .max_inner = 3, .tolerance = 1e-30},
                        fs::BoundaryData{wind});
  solver.set_interfaces(axes(), conservative);
  const double omega = 0.3 / 0.9;  // tip Mach 0.3
  const int steps = 24;
  const double dt = 2.0 * std::numbers::pi / omega / steps;
  solver.set_zone_poses(poses(mesh, 0.0, omega));
  solver.set_state([&](double, double, double) { return wind; });
  for (int n = 1; n <= steps; ++n) (void)solver.advance_zones(dt, poses(mesh, n * dt, omega));
  const double worst = fs::testing::max_deviation_from(solver, wind);
  std::printf("uniform flow after one revolution (%d steps, %s): max deviation %.3e\n", steps,
              conservative ? "conservative" : "eq. (4) ghosts", worst);
  return worst;
}

}  // namespace

TEST(SlidingFlow, UniformFlowStaysUniformOverAFullRevolution) { EXPECT_LT(uniform_flow_deviation(false), 1e-12); }

// A vortex about the axis of rotor zone A, turning in it (time/turned_start.hpp): the flow is
// steady and axisymmetric, yet every cell of the zone sees its velocity turn 6 degrees a step.
// Started from q^n, 3 inner iterations a step close part of that and leave the rest behind, a
// force against the zone's turn; started with the zone's turn they follow the converged steps.
namespace {

struct VortexRun {
  std::vector<fs::Primitive> zone_a;  // zone A's cells after the steps
  double first_residual = 0.0;        // of the last step
};

VortexRun turn_zone_a_through_its_vortex(bool turned_start, int max_inner) {
  const fs::Mesh mesh = fs::build_mesh(raw_two_zones());
  const fs::Primitive still{1.0, 0.0, 0.0, 0.0, 1.0 / 1.4};
  const fs::InterfaceAxis a = axes()[0];
  fs::FlowSolver solver(mesh, fs::SchemeParams{},
                        {.cfl = 2.0, .max_inner = max_inner, .tolerance = 1e-30, .turned_start = turned_start},
                        fs::BoundaryData{still});
  solver.set_interfaces(axes(), false);
  const double omega = 0.3 / 0.9, dt = 2.0 * std::numbers::pi / omega / 60.0;  // tip Mach 0.3, 6 degrees a step
  auto zone_poses = [&](double t) {
    std::vector<fs::RigidPose> p(mesh.zones.size());
    for (std::size_t k = 0; k < p.size(); ++k)
      if (mesh.zones[k] == "rotor_" + a.name) p[k] = fs::turned_about({}, a.hub, a.axis, omega * t);
    return p;
  };
  solver.set_zone_poses(zone_poses(0.0));
  // u_theta = U (r/c) exp((1 - r^2/c^2)/2) about A's axis, in radial balance: p = p_inf - U^2 e^(1 - r^2/c^2) / 2.
  const double U = 0.1, c = 0.5;
  solver.set_state([&](double x, double y, double z) {
    const flightsim::Vec3 d = flightsim::Vec3{x, y, z} - a.hub;
    const flightsim::Vec3 radial = d - flightsim::dot(d, a.axis) * a.axis;
    const double s = flightsim::dot(radial, radial) / (c * c);
    const flightsim::Vec3 u = (U / c * std::exp(0.5 * (1.0 - s))) * flightsim::cross(a.axis, radial);
    return fs::Primitive{1.0, u.x, u.y, u.z, still.p - 0.5 * U * U * std::exp(1.0 - s)};
  });
  VortexRun run;
  for (int n = 1; n <= 8; ++n) run.first_residual = solver.advance_zones(dt, zone_poses(n * dt)).residual_first;
  for (fs::CellIdx i = 0; i < mesh.n_owned; ++i)
    if (mesh.zones[mesh.cells.zone[i]] == "rotor_" + a.name) run.zone_a.push_back(solver.primitive(i));
  return run;
}

double largest_velocity_difference(const VortexRun& x, const VortexRun& y) {
  double d = 0.0;
  for (std::size_t i = 0; i < x.zone_a.size(); ++i)
    d = std::max(d, std::hypot(x.zone_a[i].u - y.zone_a[i].u, x.zone_a[i].v - y.zone_a[i].v, x.zone_a[i].w - y.zone_a[i].w));
  return d;
}

}  // namespace

TEST(SlidingFlow, AZoneTurningThroughAnAxisymmetricFlowStartsEachStepTurnedWithIt) {
  const VortexRun converged = turn_zone_a_through_its_vortex(true, 160);  // where either start ends up
  const VortexRun turned = turn_zone_a_through_its_vortex(true, 3);
  const VortexRun previous = turn_zone_a_through_its_vortex(false, 3);
  const double lag_turned = largest_velocity_difference(turned, converged);
  const double lag_previous = largest_velocity_difference(previous, converged);
  std::printf("zone A (%zu cells), 8 steps of 6 degrees, 3 inner iterations a step: from q^n turned %.3e, from q^n "
              "%.3e off the converged steps (vortex peak 0.1); first residual of the last step %.2e and %.2e\n",
              converged.zone_a.size(), lag_turned, lag_previous, turned.first_residual, previous.first_residual);
  EXPECT_LT(lag_turned, 0.006);
  EXPECT_LT(lag_turned, 0.1 * lag_previous);
}

// The conservative pieces' area vectors are closed on both sides except for each part's rim
// mismatch (the two sides' rim polygons differ), which pieces of one part cannot carry: a
// uniform flow drifts by that, 2e-5 in a revolution (7e-2 without the closing correction).
TEST(SlidingFlow, ConservativePiecesKeepAUniformFlowToTheRimMismatch) {
  EXPECT_LT(uniform_flow_deviation(true), 1e-4);
}

namespace {

// A closed sphere (its far field turned into a slip wall) holding both zones, at angles where
// no face lines up, with a flow that is not uniform: the sum of the spatial residual over all
// cells is what crosses the sphere: nothing for mass and energy.
std::array<double, 5> residual_sums(bool conservative, std::array<double, 5>& scale) {
  fs::RawMesh raw = raw_two_zones();
  for (auto& g : raw.groups)
    if (g.name.rfind("farfield", 0) == 0) g.name = "wall_sphere";
  static fs::Mesh mesh;
  mesh = fs::build_mesh(raw);
  const fs::GasParams gas{};
  fs::FlowSolver solver(mesh, fs::SchemeParams{}, fs::DualTimeParams{}, fs::BoundaryData{{1.0, 0, 0, 0, 1.0 / gas.gamma}});
  solver.set_interfaces(axes(), conservative);
  solver.set_zone_poses(poses(mesh, 0.37, 1.0));
  solver.set_state([&](double x, double y, double z) {
    const double bump = std::exp(-(x * x + (y - 0.1) * (y - 0.1) + z * z));
    return fs::Primitive{1.0 + 0.2 * bump, 0.1 * std::sin(2 * y), 0.05 * x, -0.08 * std::cos(z), (1.0 + 0.3 * bump) / gas.gamma};
  });
  const fs::Field5& r = solver.steady_residual();
  std::array<double, 5> sum{};
  scale = {};
  for (fs::CellIdx i = 0; i < mesh.n_owned; ++i)
    for (int k = 0; k < 5; ++k) sum[k] += r.c[k][i], scale[k] += std::abs(r.c[k][i]);
  return sum;
}

}  // namespace

TEST(SlidingFlow, ConservativeOptionConservesMassAndEnergyExactly) {
  std::array<double, 5> scale{}, scale_eq4{};
  const auto sum = residual_sums(true, scale);
  const auto eq4 = residual_sums(false, scale_eq4);
  std::printf("sum of residuals / sum of |residuals|: mass %.2e, energy %.2e (conservative); %.2e, %.2e (eq. 4 ghosts)\n",
              std::abs(sum[0]) / scale[0], std::abs(sum[4]) / scale[4], std::abs(eq4[0]) / scale_eq4[0],
              std::abs(eq4[4]) / scale_eq4[4]);
  EXPECT_LT(std::abs(sum[0]), 1e-13 * scale[0]);
  EXPECT_LT(std::abs(sum[4]), 1e-13 * scale[4]);
  // The references' ghost states do not conserve: the check above can tell the difference.
  EXPECT_GT(std::abs(eq4[0]), 1e3 * std::abs(sum[0]));
}

TEST(SlidingFlow, ZonesMeshedConformalCannotMoveApart) {
  // A node shared with another zone: the solver refuses to turn that zone apart from zone 0.
  fs::Mesh mesh = fs::build_mesh(raw_two_zones());
  ASSERT_EQ(mesh.zones[0], "body");
  fs::CellIdx c = 0;
  while (mesh.cells.zone[c] == 0) ++c;
  mesh.node_zone[mesh.cells.nodes[mesh.cells.node_offset[c]]] = fs::shared_zone_node;
  fs::FlowSolver solver(mesh, fs::SchemeParams{}, fs::DualTimeParams{}, fs::BoundaryData{{1.0, 0, 0, 0, 1.0 / 1.4}});
  auto p = poses(mesh, 0.0, 1.0);
  EXPECT_NO_THROW(solver.set_zone_poses(p));
  p[mesh.cells.zone[c]] = fs::turned_about({}, {0, 0, 0}, {0, 1, 0}, 0.1);
  EXPECT_THROW(solver.set_zone_poses(p), std::invalid_argument);
}

TEST(SlidingFlow, InterfacesWithoutTheirRotorsAreRefused) {
  const fs::Mesh mesh = fs::build_mesh(raw_two_zones());
  fs::FlowSolver solver(mesh, fs::SchemeParams{}, fs::DualTimeParams{}, fs::BoundaryData{{1.0, 0, 0, 0, 1.0 / 1.4}});
  solver.set_state([](double, double, double) { return fs::Primitive{1.0, 0, 0, 0, 1.0 / 1.4}; });
  try {
    (void)solver.advance(0.1, fs::RigidPose{});
    ADD_FAILURE() << "stepped a sliding mesh without coupling its interfaces";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("interface_"), std::string::npos) << e.what();
  }
}
