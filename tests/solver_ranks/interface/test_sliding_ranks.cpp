// SPDX-License-Identifier: MIT
// Sliding interfaces on a partition: the faces of both sides spread over the ranks (the
// partition ignores zones) give the serial field to 1e-12, with eq. (4) ghosts and with the
// conservative fluxes. The same test at 1, 2 and 3 ranks; the serial reference runs on rank 0.
#include "parallel/distribute.hpp"
#include "support/mpi_test_mesh.hpp"
#include "time/flow_solver.hpp"
#include "two_zone_mesh.hpp"

#include "support/flow_checks.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

namespace fs = flightsim::solver;
namespace ft = flightsim::solver::testing;

namespace {

const fs::Mesh& global_mesh() {
  static const fs::Mesh m =
      ft::shared_test_mesh("two_zones", [](const std::filesystem::path& p) { ft::write_two_zone_mesh(p); });
  return m;
}

fs::Primitive initial(double x, double y, double z) {
  const double bump = std::exp(-((x + 1.3) * (x + 1.3) + (y - 0.3) * (y - 0.3) + z * z) / 0.2);
  return {1.0 + 0.2 * bump, 0.1, 0.05 * x, -0.03 * z, (1.0 + 0.3 * bump) / 1.4};
}

constexpr fs::DualTimeParams time_params{.cfl = 2.0, .max_inner = 3, .tolerance = 0.0};
constexpr int steps = 5;
constexpr double dt = 0.05, omega = 0.35;

void run(fs::FlowSolver& s, bool conservative) {
  s.set_interfaces(ft::two_zone_axes(), conservative);
  s.set_zone_poses(ft::two_zone_poses(s.mesh(), 0.0, omega));
  s.set_state(initial);
  for (int n = 1; n <= steps; ++n) (void)s.advance_zones(dt, ft::two_zone_poses(s.mesh(), n * dt, omega));
}

void check_against_serial(bool conservative) {
  const fs::Mesh& g = global_mesh();
  fs::RankMesh rm = fs::distribute_mesh(g, MPI_COMM_WORLD);
  const fs::BoundaryData bc{{1.0, 0.1, 0.0, 0.0, 1.0 / 1.4}};
  fs::FlowSolver par(rm.mesh, {}, time_params, bc, rm.exchange.get());
  run(par, conservative);
  // How many interface faces this rank holds, summed: each face on exactly one rank.
  double faces[2] = {0.0, 0.0};
  for (const fs::Patch& p : rm.mesh.patches)
    if (p.kind == fs::BoundaryKind::interface) faces[0] += p.end - p.begin, faces[1] += p.end > p.begin ? 1.0 : 0.0;
  rm.exchange->sum(faces);
  const std::vector<double> q_par = fs::gather_to_root(rm.mesh, par.conserved(), MPI_COMM_WORLD);
  if (ft::world_rank() != 0) return;

  fs::FlowSolver ser(g, {}, time_params, bc);
  run(ser, conservative);
  double interface_faces = 0.0;
  for (const fs::Patch& p : g.patches)
    if (p.kind == fs::BoundaryKind::interface) interface_faces += p.end - p.begin;
  EXPECT_EQ(faces[0], interface_faces);
  const auto [diff, change] = ft::compare_with_serial(g, q_par, ser, initial);
  int ranks = 1;
  MPI_Comm_size(MPI_COMM_WORLD, &ranks);
  std::printf("%s, %d ranks (interface patches held %.0f times over the ranks): max |q_N - q_1| / max |q_1| = %.3e "
              "(flow changed by %.3f)\n",
              conservative ? "conservative" : "eq. (4) ghosts", ranks, faces[1], diff, change);
  EXPECT_GT(change, 1e-3);
  EXPECT_LE(diff, 1e-12);
}

}  // namespace

TEST(SlidingRanks, GhostStatesGiveTheSerialField) { check_against_serial(false); }
TEST(SlidingRanks, ConservativeFluxesGiveTheSerialField) { check_against_serial(true); }
