// SPDX-License-Identifier: MIT
// Partitioned runs equal the serial run: the same test at 1, 2 and 3 ranks (ctest runs it
// serially and under mpiexec). Limited second order on a tumbling, accelerating grid with a
// shear layer, a pressure pulse and a wall, fixed inner iterations; the serial reference runs
// on rank 0 in the same process.
#include "mesh/partition.hpp"
#include "parallel/distribute.hpp"
#include "support/mpi_test_mesh.hpp"
#include "time/flow_solver.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>

namespace fs = flightsim::solver;
namespace ft = flightsim::solver::testing;

namespace {

using ft::world_rank;
int world_size() {
  int n = 1;
  MPI_Comm_size(MPI_COMM_WORLD, &n);
  return n;
}

const fs::Mesh& global_mesh() {
  static const fs::Mesh m = ft::shared_test_mesh("ranks_box", [](const std::filesystem::path& p) {
    ft::write_kuhn_tetra_box(p, 1.0, 0.8, 0.6, 7, 5, 4, 0.25, "farfield", "wall_sides");
  });
  return m;
}

fs::RigidPose pose_at(double t) {
  return {{0.2 * t + 0.5 * t * t, -0.1 * t, 0.05 * t}, fs::axis_angle({0.2, 1, 0.4}, 0.6 * t + 0.3 * t * t)};
}

fs::Primitive initial(double x, double y, double z) {
  const double r2 = (x - 0.4) * (x - 0.4) + (y - 0.4) * (y - 0.4) + (z - 0.3) * (z - 0.3);
  const double shear = y > 0.45 ? 0.4 : -0.1;  // a jump: the limiter is active
  return {1.0 + 0.2 * std::exp(-20 * r2), shear, 0.05 * x, 0.0, 1.0 / 1.4 + 0.3 * std::exp(-30 * r2)};
}

constexpr fs::DualTimeParams time_params{.cfl = 2.0, .max_inner = 4, .tolerance = 0.0};
constexpr int steps = 6;
constexpr double dt = 0.02;

template <class Solver>
void run(Solver& s, std::vector<flightsim::Vec3>& forces) {
  s.set_pose(pose_at(0.0));
  s.set_state(initial);
  for (int n = 0; n < steps; ++n) {
    const auto f = s.wall_forces({0.5, 0.4, 0.3});
    flightsim::Vec3 total{};
    for (const auto& p : f) total += p.force_inertial + p.moment_inertial;
    forces.push_back(total);
    (void)s.advance(dt, pose_at(dt * (n + 1)));
  }
}

// What rank r receives from each neighbour is, cell for cell, what that neighbour sends it.
void expect_plans_match(const std::vector<fs::LocalMesh>& locals, int r) {
  const fs::Mesh& m = locals[r].mesh;
  for (const auto& nb : locals[r].halo.neighbours) {
    const auto& other = locals[nb.rank].halo.neighbours;
    const auto it = std::find_if(other.begin(), other.end(), [&](const auto& o) { return o.rank == r; });
    ASSERT_NE(it, other.end());
    ASSERT_EQ(it->send.size(), nb.recv_count);
    for (std::size_t k = 0; k < it->send.size(); ++k)
      ASSERT_EQ(locals[nb.rank].mesh.cells.global_id[it->send[k]], m.cells.global_id[nb.recv_begin + k]);
  }
}

}  // namespace

TEST(Partition, EveryCellOwnedOnceAndHaloPlansMatch) {
  const fs::Mesh& g = global_mesh();
  const int n = world_size();
  const auto part = fs::partition_cells(g, n);
  std::vector<int> owners(g.n_cells(), 0);
  std::vector<fs::LocalMesh> locals;
  for (int r = 0; r < n; ++r) locals.push_back(fs::extract_local_mesh(g, part, r));
  std::size_t faces = 0;
  for (int r = 0; r < n; ++r) {
    const fs::Mesh& m = locals[r].mesh;
    for (fs::CellIdx i = 0; i < m.n_owned; ++i) ++owners[m.cells.global_id[i]];
    faces += m.faces.n_inner + (m.n_faces() - m.faces.n_interior);
    EXPECT_GT(m.n_owned, g.n_cells() / (2 * n)) << "rank " << r << " is starved";
    expect_plans_match(locals, r);
  }
  for (fs::CellIdx c = 0; c < g.n_cells(); ++c) ASSERT_EQ(owners[c], 1);
  std::size_t cut = 0;
  for (int r = 0; r < n; ++r) cut += locals[r].mesh.faces.n_interior - locals[r].mesh.faces.n_inner;
  EXPECT_EQ(faces + cut / 2, g.n_faces());  // each cut face is held by both sides
}

namespace {
void expect_ranks_give_the_serial_run(const fs::SchemeParams& scheme);
}  // namespace

TEST(Partition, RanksGiveTheSerialFieldAndForcesTo1e12) { expect_ranks_give_the_serial_run({}); }

// The node-neighbour gradients read cells two face layers away: the deeper halo must bring them.
TEST(Partition, NodeNeighbourGradientsOnRanksGiveTheSerialRun) {
  fs::SchemeParams scheme;
  scheme.gradients = fs::GradientScheme::least_squares_nodes;
  expect_ranks_give_the_serial_run(scheme);
  scheme.reconstruction = fs::Reconstruction::unlimited;
  expect_ranks_give_the_serial_run(scheme);
}

TEST(Partition, NodeHaloHoldsEveryNodeNeighbourAndPlansMatch) {
  const fs::Mesh& g = global_mesh();
  const int n = world_size();
  const auto part = fs::partition_cells(g, n);
  std::vector<fs::LocalMesh> locals;
  for (int r = 0; r < n; ++r) locals.push_back(fs::extract_local_mesh(g, part, r, fs::HaloDepth::nodes));
  const fs::NodeStencil whole(g);
  for (int r = 0; r < n; ++r) {
    const fs::Mesh& m = locals[r].mesh;
    const fs::NodeStencil local(m);
    for (fs::CellIdx i = 0; i < m.n_owned; ++i) {  // the same neighbours, by global id
      const auto gi = m.cells.global_id[i];
      std::vector<std::uint64_t> a, b;
      for (auto k = local.offset[i]; k < local.offset[i + 1]; ++k) a.push_back(m.cells.global_id[local.cells[k]]);
      for (auto k = whole.offset[gi]; k < whole.offset[gi + 1]; ++k) b.push_back(whole.cells[k]);
      std::sort(a.begin(), a.end());
      ASSERT_EQ(a, b) << "rank " << r << " cell " << gi;
    }
    expect_plans_match(locals, r);
  }
}

namespace {
void expect_ranks_give_the_serial_run(const fs::SchemeParams& scheme) {
  const fs::Mesh& g = global_mesh();
  fs::RankMesh rm = fs::distribute_mesh(g, MPI_COMM_WORLD, fs::halo_depth_for(scheme));
  const fs::BoundaryData bc{{1.0, 0.1, 0.0, 0.0, 1.0 / 1.4}};
  fs::FlowSolver par(rm.mesh, scheme, time_params, bc, rm.exchange.get());
  std::vector<flightsim::Vec3> f_par;
  run(par, f_par);
  // Partial forces summed over the ranks.
  std::vector<double> flat;
  for (const auto& v : f_par) flat.insert(flat.end(), {v.x, v.y, v.z});
  rm.exchange->sum(flat);
  const std::vector<double> q_par = fs::gather_to_root(rm.mesh, par.conserved(), MPI_COMM_WORLD);
  if (world_rank() != 0) return;

  fs::FlowSolver ser(g, scheme, time_params, bc);
  std::vector<flightsim::Vec3> f_ser;
  run(ser, f_ser);
  double scale = 0.0, diff = 0.0, change = 0.0;
  for (fs::CellIdx c = 0; c < g.n_cells(); ++c)
    for (int k = 0; k < 5; ++k) {
      const double s = ser.conserved().c[k][c];
      scale = std::max(scale, std::abs(s));
      diff = std::max(diff, std::abs(q_par[5 * c + k] - s));
    }
  for (fs::CellIdx c = 0; c < g.n_cells(); ++c) {
    const fs::Primitive w0 = initial(g.cells.cx[c], g.cells.cy[c], g.cells.cz[c]);
    change = std::max(change, std::abs(ser.conserved().c[0][c] - w0.rho));
  }
  ::testing::Test::RecordProperty("max_rel_diff", std::to_string(diff / scale));
  std::printf("ranks %d: max |q_N - q_1| / max |q_1| = %.3e (flow changed by %.3f)\n", world_size(), diff / scale, change);
  EXPECT_GT(change, 1e-2);  // the flow really evolved
  EXPECT_LE(diff / scale, 1e-12);
  // Forces (a wall on each z side: mostly cancelling) against their largest value in the run.
  double f_scale = 0.0, f_diff = 0.0;
  for (int n = 0; n < steps; ++n) {
    f_scale = std::max(f_scale, flightsim::norm(f_ser[n]));
    f_diff = std::max(f_diff, flightsim::norm(flightsim::Vec3{flat[3 * n], flat[3 * n + 1], flat[3 * n + 2]} - f_ser[n]));
  }
  std::printf("ranks %d: forces max diff / max |F| = %.3e (max |F| %.3e)\n", world_size(), f_diff / f_scale, f_scale);
  EXPECT_GT(f_scale, 1e-3);
  EXPECT_LE(f_diff, 1e-12 * f_scale);
}
}  // namespace

namespace {
// Converged on the ranks and serially, one scheme's three steps; max |q_N - q_1| / max |q_1|.
void expect_converged_partition_is_serial(const fs::DualTimeParams& time, const fs::SchemeParams& scheme,
                                          const char* label) {
  const fs::Mesh& g = global_mesh();
  const fs::BoundaryData bc{{1.0, 0.1, 0.0, 0.0, 1.0 / 1.4}};
  auto three_steps = [&](fs::FlowSolver& s) {
    s.set_pose(pose_at(0.0));
    s.set_state(initial);
    fs::InnerStats st;
    for (int n = 0; n < 3; ++n) st = s.advance(dt, pose_at(dt * (n + 1)));
    return st;
  };
  fs::RankMesh rm = fs::distribute_mesh(g, MPI_COMM_WORLD);
  fs::FlowSolver par(rm.mesh, scheme, time, bc, rm.exchange.get());
  const fs::InnerStats st_par = three_steps(par);
  const std::vector<double> q_par = fs::gather_to_root(rm.mesh, par.conserved(), MPI_COMM_WORLD);
  if (world_rank() != 0) return;
  fs::FlowSolver ser(g, scheme, time, bc);
  const fs::InnerStats st_ser = three_steps(ser);
  double scale = 0.0, diff = 0.0;
  for (fs::CellIdx c = 0; c < g.n_cells(); ++c)
    for (int k = 0; k < 5; ++k) {
      const double s = ser.conserved().c[k][c];
      scale = std::max(scale, std::abs(s));
      diff = std::max(diff, std::abs(q_par[5 * c + k] - s));
    }
  std::printf("ranks %d, %s to %.0e: %d / %d iterations (ranks / serial), max |q_N - q_1| / max |q_1| = %.3e\n",
              world_size(), label, time.tolerance, st_par.iterations, st_ser.iterations, diff / scale);
  ASSERT_LE(st_par.residual_last, time.tolerance * st_par.residual_first);
  EXPECT_LE(diff / scale, 1e-8);
}
}  // namespace

// LU-SGS sweeps each rank's own cells (block Jacobi across ranks), so partitioned iterates are
// not the serial ones; converged, both solve the same step equations and must agree to about
// the tolerance.
TEST(Partition, LusgsConvergedOnRanksGivesTheSerialField) {
  const fs::DualTimeParams lusgs{.inner = fs::InnerScheme::lusgs, .cfl = fs::DualTimeParams::lusgs_default_cfl,
                                 .max_inner = 2000, .tolerance = 1e-9};
  expect_converged_partition_is_serial(lusgs, {}, "LU-SGS");
}

// Newton-Krylov: FGMRES's inner products are global, its preconditioner is the block-Jacobi
// sweeps; converged, the serial field again (first order: a differentiable residual).
TEST(Partition, NewtonKrylovConvergedOnRanksGivesTheSerialField) {
  const fs::DualTimeParams nk{.inner = fs::InnerScheme::newton_krylov, .cfl = fs::DualTimeParams::lusgs_default_cfl,
                              .max_inner = 200, .tolerance = 1e-9};
  fs::SchemeParams first_order;
  first_order.reconstruction = fs::Reconstruction::first_order;
  expect_converged_partition_is_serial(nk, first_order, "Newton-Krylov");
}
