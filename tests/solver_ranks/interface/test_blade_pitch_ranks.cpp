// SPDX-License-Identifier: MIT
// Pitching blades on a partition: the resolved rotor of pitch_rotor_mesh turning while its
// blades follow a collective and cyclic law, a flow with a pressure bump starting about it,
// walls and all four interfaces spread over the ranks; 1, 2 and 3 ranks give the serial field
// to 1e-12 (the serial reference runs on rank 0).
#include "motion/spinning_rotors.hpp"
#include "parallel/distribute.hpp"
#include "pitch_rotor_mesh.hpp"
#include "support/mpi_test_mesh.hpp"
#include "time/flow_solver.hpp"

#include "support/flow_checks.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

namespace fs = flightsim::solver;
namespace ft = flightsim::solver::testing;

namespace {

constexpr double deg = std::numbers::pi / 180.0;

fs::Primitive initial(double x, double y, double z) {
  const double bump = std::exp(-((x - 0.6) * (x - 0.6) + (y - 0.2) * (y - 0.2) + z * z) / 0.1);
  return {1.0 + 0.2 * bump, 0.05, -0.1, 0.02, (1.0 + 0.3 * bump) / 1.4};
}

constexpr fs::DualTimeParams time_params{.cfl = 2.0, .max_inner = 3, .tolerance = 0.0};
constexpr int steps = 4;
constexpr double dt = 0.05, omega = 1.2;

void run(fs::FlowSolver& s) {
  s.set_interfaces(ft::pitch_rotor_axes(), false);
  fs::SpinningRotors rotors(s.mesh(), ft::pitch_rotor_turns());
  s.set_zone_poses(rotors.poses({}));
  s.set_state(initial);
  for (int n = 1; n <= steps; ++n) {
    const fs::SpinningRotors::PitchCommand law{(12.0 + n) * deg, 3.0 * deg, -2.0 * deg};
    rotors.set_pitch(std::span(&law, 1));
    rotors.turn(std::vector<double>{omega}, dt);
    (void)s.advance_zones(dt, rotors.poses({}));
  }
}

}  // namespace

TEST(BladePitchRanks, PitchingBladesGiveTheSerialField) {
  const fs::Mesh g = ft::shared_test_mesh("pitch_rotor", ft::write_pitch_rotor_mesh);
  fs::RankMesh rm = fs::distribute_mesh(g, MPI_COMM_WORLD);
  const fs::BoundaryData bc{{1.0, 0.05, -0.1, 0.02, 1.0 / 1.4}};
  fs::FlowSolver par(rm.mesh, {}, time_params, bc, rm.exchange.get());
  run(par);
  const std::vector<double> q_par = fs::gather_to_root(rm.mesh, par.conserved(), MPI_COMM_WORLD);
  if (ft::world_rank() != 0) return;
  fs::FlowSolver ser(g, {}, time_params, bc);
  run(ser);
  const auto [diff, change] = ft::compare_with_serial(g, q_par, ser, initial);
  int ranks = 1;
  MPI_Comm_size(MPI_COMM_WORLD, &ranks);
  std::printf("pitching blades, %d ranks, %u cells: max |q_N - q_1| / max |q_1| = %.3e (flow changed by %.3f)\n", ranks,
              g.n_cells(), diff, change);
  EXPECT_GT(change, 1e-3);
  EXPECT_LE(diff, 1e-12);
}
