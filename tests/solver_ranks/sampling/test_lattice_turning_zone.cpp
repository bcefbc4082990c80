// SPDX-License-Identifier: MIT
// The viewer's lattice over a turning rotor zone (issue 4 with issue 8): a field carried round
// by the zone is sampled where the zone's cells are now, not where they started, on 1 and 2
// ranks alike. The two-zone case of interface/two_zone_mesh.hpp; rotor A (axis y through
// (-1.3, 0, 0)) turned by 0.8 rad.
#include "interface/two_zone_mesh.hpp"
#include "parallel/distribute.hpp"
#include "sampling/lattice_sampler.hpp"
#include "support/mpi_test_mesh.hpp"
#include "time/flow_solver.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

namespace fs = flightsim::solver;
namespace ft = flightsim::solver::testing;

namespace {

double field(double x, double, double z) { return 1.0 + 0.1 * std::sin(3.0 * x + 2.0 * z); }

// Points in rotor A's thin disk zone (|y| < 0.045 there) and round it.
const fs::LatticeGeometry lattice{{-2.4, -0.03, -1.1}, {0.1, 0.03, 0.1}, {23, 3, 23}};
constexpr double turn = 0.8;
const flightsim::Vec3 hub_a{-1.3, 0.0, 0.0};

// The lattice with the zone turned, each cell's pressure holding the field at its place in its
// own zone's frame (so the field turns with the zone).
std::vector<double> sample(const fs::Mesh& m, fs::Exchange* ex, bool tell_poses) {
  fs::FlowSolver solver(m, {}, {}, fs::BoundaryData{{1.0, 0.0, 0.0, 0.0, 1.0 / 1.4}}, ex);
  solver.set_zone_poses(ft::two_zone_poses(m, 0.0, 1.0));
  solver.set_state([](double x, double y, double z) { return fs::Primitive{1.0, 0.0, 0.0, 0.0, field(x, y, z) / 1.4}; });
  solver.set_zone_poses(ft::two_zone_poses(m, turn, 1.0));  // the cells move, their states stay
  fs::LatticeSampler s(m, lattice, ex);
  s.sample(solver.conserved(), solver.gas(), fs::RigidPose{}, solver.state_gradients(),
           tell_poses ? solver.zone_poses() : std::span<const fs::RigidPose>{});
  return s.values();
}

// Meshed by rank 0 and read by all (meshing on each rank need not give the same mesh).
const fs::Mesh& global_mesh() {
  static const fs::Mesh m =
      ft::shared_test_mesh("lattice_two_zones", [](const std::filesystem::path& p) { ft::write_two_zone_mesh(p); });
  return m;
}

}  // namespace

TEST(LatticeTurningZone, PointsInATurnedZoneSeeItsCellsWhereTheyAreNow) {
  const fs::Mesh& m = global_mesh();
  fs::RankMesh rm = fs::distribute_mesh(m, MPI_COMM_WORLD);
  const std::vector<double> par = sample(rm.mesh, rm.exchange.get(), true);
  if (ft::world_rank() != 0) return;
  const std::vector<double> ser = sample(m, nullptr, true), stale = sample(m, nullptr, false);
  ASSERT_EQ(par.size(), ser.size());
  std::size_t differ = 0;
  for (std::size_t p = 0; p < ser.size(); ++p) differ += par[p] != ser[p];
  EXPECT_EQ(differ, 0u);  // 2 ranks give the serial lattice bit for bit
  // Inside A's zone (well within its radius 0.99): the field at the point turned back by 0.8 rad.
  const std::size_t n = lattice.size();
  double now = 0.0, before = 0.0;
  int inside = 0;
  for (int k = 0; k < lattice.dims[2]; ++k)
    for (int j = 0; j < lattice.dims[1]; ++j)
      for (int i = 0; i < lattice.dims[0]; ++i) {
        const std::size_t p = (static_cast<std::size_t>(k) * lattice.dims[1] + j) * lattice.dims[0] + i;
        const double x = lattice.origin.x + i * lattice.spacing.x - hub_a.x, z = lattice.origin.z + k * lattice.spacing.z;
        if (std::hypot(x, z) > 0.8) continue;
        ++inside;
        const double X = hub_a.x + x * std::cos(turn) - z * std::sin(turn), Z = x * std::sin(turn) + z * std::cos(turn);
        const double want = field(X, 0.0, Z) / 1.4;
        now += std::abs(ser[4 * n + p] - want), before += std::abs(stale[4 * n + p] - want);
      }
  now /= inside, before /= inside;
  std::printf("%d points in the turned zone: mean error %.4f (where the cells are now), %.4f (where they started); "
              "field amplitude %.4f\n", inside, now, before, 0.1 / 1.4);
  EXPECT_GT(inside, 100);
  EXPECT_LT(now, 0.01);
  EXPECT_GT(before, 3.0 * now);
}

// The search over turning zones' cells is kept while every zone sits at the body's pose (an
// actuator disk's zone, the flights' common case) and made again once one turns: one sampler
// kept through rest, rest, a turn and rest again gives a fresh sampler's lattice each time,
// bit for bit, on 1 and 2 ranks.
TEST(LatticeTurningZone, ASamplerKeptThroughRestAndTurnsGivesAFreshOnesLattice) {
  const fs::Mesh& m = global_mesh();
  fs::RankMesh rm = fs::distribute_mesh(m, MPI_COMM_WORLD);
  fs::FlowSolver solver(rm.mesh, {}, {}, fs::BoundaryData{{1.0, 0.0, 0.0, 0.0, 1.0 / 1.4}}, rm.exchange.get());
  solver.set_zone_poses(ft::two_zone_poses(rm.mesh, 0.0, 1.0));
  solver.set_state([](double x, double y, double z) { return fs::Primitive{1.0, 0.0, 0.0, 0.0, field(x, y, z) / 1.4}; });
  fs::LatticeSampler kept(rm.mesh, lattice, rm.exchange.get());
  int differ_from_rest = 0;
  std::vector<double> at_rest;
  for (const double angle : {0.0, 0.0, turn, 0.0, 0.0}) {
    solver.set_zone_poses(ft::two_zone_poses(rm.mesh, angle, 1.0));
    kept.sample(solver.conserved(), solver.gas(), fs::RigidPose{}, solver.state_gradients(), solver.zone_poses());
    fs::LatticeSampler fresh(rm.mesh, lattice, rm.exchange.get());
    fresh.sample(solver.conserved(), solver.gas(), fs::RigidPose{}, solver.state_gradients(), solver.zone_poses());
    ASSERT_EQ(kept.values().size(), fresh.values().size());
    std::size_t differ = 0;
    for (std::size_t p = 0; p < kept.values().size(); ++p) differ += kept.values()[p] != fresh.values()[p];
    EXPECT_EQ(differ, 0u) << "at " << angle << " rad";
    if (angle == 0.0 && at_rest.empty()) at_rest = kept.values();
    if (angle == turn) differ_from_rest = kept.values() != at_rest;
  }
  EXPECT_EQ(differ_from_rest, 1);  // the turn is seen (the case is not trivially equal)
}
