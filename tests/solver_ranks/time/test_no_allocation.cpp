// SPDX-License-Identifier: MIT
// The time loop allocates nothing (issue 3, "speed by design"): count operator new calls
// during advance() and wall_forces() on a moving grid, and (issue 4) during steps of zones
// turning behind sliding interfaces, with eq. (4) ghosts and with the conservative pieces, and
// while an actuator disk's nacelle converts.
#include "mesh/gmsh_reader.hpp"
#include "rotor/actuator_disk.hpp"
#include "rotor/polar_file.hpp"
#include "support/test_meshes.hpp"
#include "time/flow_solver.hpp"
#ifdef FLIGHTSIM_HAVE_TWO_ZONE_MESH
#include "interface/two_zone_mesh.hpp"
#include "mesh/mesh_builder.hpp"
#endif

#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>
#include <numbers>
#include <vector>

namespace {
std::atomic<bool> counting{false};
std::atomic<long> allocations{0};
}  // namespace

void* operator new(std::size_t n) {
  if (counting.load(std::memory_order_relaxed)) allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(n == 0 ? 1 : n)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace fs = flightsim::solver;
namespace ft = flightsim::solver::testing;

TEST(TimeLoop, AllocationCounterSeesAllocations) {
  allocations = 0;
  counting = true;
  { std::vector<int> v(10); }
  counting = false;
  EXPECT_EQ(allocations.load(), 1);
}

TEST(TimeLoop, AdvanceAndForcesAllocateNothing) {
  ft::TempMesh file("noalloc");
  ft::write_kuhn_tetra_box(file.path(), 1.0, 1.0, 1.0, 4, 4, 4, 0.2, "farfield", "wall_lid");
  const fs::Mesh mesh = fs::load_gmsh_mesh(file.path());
  const fs::Primitive inf{1.0, 0.2, 0.0, 0.0, 1.0 / 1.4};
  for (const auto gradients : {fs::GradientScheme::least_squares, fs::GradientScheme::green_gauss,
                               fs::GradientScheme::green_gauss_lsq_corrected}) {
    fs::SchemeParams scheme;
    scheme.gradients = gradients;
    fs::FlowSolver solver(mesh, scheme, {.max_inner = 3}, {inf});
    solver.set_pose({});
    solver.set_state([&](double x, double, double) { return fs::Primitive{1.0 + 0.1 * x, 0.2, 0.0, 0.0, 0.7}; });
    allocations = 0;
    counting = true;
    for (int n = 1; n <= 3; ++n) {
      (void)solver.advance(0.01, {{0.01 * n, 0.0, 0.0}, fs::axis_angle({0, 0, 1}, 0.02 * n)});
      (void)solver.wall_forces({0.5, 0.5, 0.5});
    }
    counting = false;
    EXPECT_EQ(allocations.load(), 0) << "gradient scheme " << static_cast<int>(gradients);
  }
}

TEST(TimeLoop, LusgsAndNewtonKrylovStepsAllocateNothing) {
  ft::TempMesh file("noalloc_lusgs");
  ft::write_kuhn_tetra_box(file.path(), 1.0, 1.0, 1.0, 4, 4, 4, 0.2, "farfield", "wall_lid");
  const fs::Mesh mesh = fs::load_gmsh_mesh(file.path());
  const fs::Primitive inf{1.0, 0.2, 0.0, 0.0, 1.0 / 1.4};
  for (const auto inner : {fs::InnerScheme::lusgs, fs::InnerScheme::newton_krylov}) {
    fs::FlowSolver solver(mesh, {}, {.inner = inner, .cfl = 1000.0, .max_inner = 3}, {inf});
    solver.set_pose({});
    solver.set_state([&](double x, double, double) { return fs::Primitive{1.0 + 0.1 * x, 0.2, 0.0, 0.0, 0.7}; });
    allocations = 0;
    counting = true;
    for (int n = 1; n <= 3; ++n)
      (void)solver.advance(0.01, {{0.01 * n, 0.0, 0.0}, fs::axis_angle({0, 0, 1}, 0.02 * n)});
    counting = false;
    EXPECT_EQ(allocations.load(), 0) << (inner == fs::InnerScheme::lusgs ? "lusgs" : "newton_krylov");
  }
}

TEST(TimeLoop, MultigridCorrectedLusgsStepsAllocateNothing) {
  ft::TempMesh file("noalloc_multigrid");
  ft::write_kuhn_tetra_box(file.path(), 1.0, 1.0, 1.0, 8, 8, 8, 0.2, "farfield", "wall_lid");
  const fs::Mesh mesh = fs::load_gmsh_mesh(file.path());
  const fs::Primitive inf{1.0, 0.2, 0.0, 0.0, 1.0 / 1.4};
  fs::FlowSolver solver(mesh, {}, {.inner = fs::InnerScheme::lusgs, .cfl = 1000.0, .max_inner = 3, .multigrid_levels = 2},
                        {inf});
  solver.set_pose({});
  solver.set_state([&](double x, double, double) { return fs::Primitive{1.0 + 0.1 * x, 0.2, 0.0, 0.0, 0.7}; });
  allocations = 0;
  counting = true;
  for (int n = 1; n <= 3; ++n) (void)solver.advance(0.01, {{0.01 * n, 0.0, 0.0}, fs::axis_angle({0, 0, 1}, 0.02 * n)});
  counting = false;
  EXPECT_EQ(allocations.load(), 0);
}

TEST(TimeLoop, AnActuatorDiskInAConvertingNacelleAllocatesNothing) {
  ft::TempMesh file("noalloc_disk");
  ft::write_kuhn_tetra_box(file.path(), 2.0, 1.0, 2.0, 12, 6, 12, 0.2, "farfield");
  const fs::Mesh mesh = fs::load_gmsh_mesh(file.path());
  const fs::AirfoilPolar polar = fs::read_polar_csv(FLIGHTSIM_SOURCE_DIR "/configs/airfoils/naca0012.csv");
  constexpr double deg = std::numbers::pi / 180.0;
  const fs::DiskRotor rotor{.name = "R1", .hub = {1.0, 0.5, 1.0}, .axis = {0.0, 1.0, 0.0}, .spin = 1, .radius = 0.7,
                            .root_cutout = 0.15, .root_chord = 0.08, .tip_chord = 0.05, .twist = -8 * deg,
                            .blades = 3, .polar = &polar, .tilt = fs::TiltLine{{1.0, 0.35, 1.0}, {0.0, 0.0, -1.0}}};
  fs::ActuatorDisk disk(rotor, {}, mesh, nullptr);
  fs::Field5 q(mesh.n_cells());
  for (fs::CellIdx i = 0; i < mesh.n_cells(); ++i) fs::scatter(q, i, fs::to_conserved({1.0, 0.0, 0.0, 0.0, 1.0 / 1.4}, {}));
  std::vector<fs::CellSource> sources;
  fs::DiskCommand command{.omega = 0.6, .collective = 9 * deg};
  auto convert = [&] {  // helicopter to aeroplane mode, a new tilt every step
    for (int n = 0; n <= 18; ++n) {
      command.tilt = 5 * n * deg;
      sources.clear();  // as ActuatorDiskSet does each step
      (void)disk.evaluate(command, q, {}, {}, sources);
    }
  };
  convert();  // the sources vector grows to its largest here
  allocations = 0;
  counting = true;
  convert();
  counting = false;
  EXPECT_EQ(allocations.load(), 0);
}

#ifdef FLIGHTSIM_HAVE_TWO_ZONE_MESH
TEST(TimeLoop, TurningZonesBehindSlidingInterfacesAllocateNothing) {
  const fs::Mesh mesh = fs::build_mesh(ft::two_zone_raw_mesh());
  const fs::Primitive wind{1.0, 0.25, -0.1, 0.15, 1.0 / 1.4};
  const double omega = 0.3, dt = 0.2;
  std::vector<std::vector<fs::RigidPose>> poses;  // made before counting
  for (int n = 0; n <= 4; ++n) poses.push_back(ft::two_zone_poses(mesh, n * dt, omega));
  for (const bool conservative : {false, true}) {
    fs::FlowSolver solver(mesh, fs::SchemeParams{}, {.max_inner = 2}, {wind});
    solver.set_interfaces(ft::two_zone_axes(), conservative);
    solver.set_zone_poses(poses[0]);
    solver.set_state([&](double x, double, double) { return fs::Primitive{1.0 + 0.05 * x, 0.25, -0.1, 0.15, 0.7}; });
    (void)solver.advance_zones(dt, poses[1]);  // the work arrays grow to the overlaps' sizes here
    allocations = 0;
    counting = true;
    for (int n = 2; n <= 4; ++n) (void)solver.advance_zones(dt, poses[n]);
    counting = false;
    EXPECT_EQ(allocations.load(), 0) << (conservative ? "conservative pieces" : "eq. (4) ghost states");
  }
}
#endif

