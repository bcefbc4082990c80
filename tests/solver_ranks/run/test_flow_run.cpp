// SPDX-License-Identifier: MIT
// Partitioned run services, at 1 and 2 ranks: restart continues bit for bit; checkpoints from
// another mesh or rank count are refused; a breakdown stops every rank with the bad cell and
// leaves a last VTU and checkpoint; the VTU series covers every cell once.
#include "run/flow_run.hpp"
#include "support/mpi_test_mesh.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <regex>
#include <sstream>

namespace fs = flightsim::solver;
namespace ft = flightsim::solver::testing;
namespace stdfs = std::filesystem;

namespace {

using ft::world_rank;

const fs::Mesh& global_mesh() {
  static const fs::Mesh m = ft::shared_test_mesh("run_box", [](const stdfs::path& p) {
    ft::write_kuhn_tetra_box(p, 1.0, 0.8, 0.6, 5, 4, 3, 0.25, "farfield", "wall_sides");
  });
  return m;
}

using ft::SharedDir;

fs::RigidPose pose_at(double t) { return {{0.3 * t * t, 0.1 * t, 0.0}, fs::axis_angle({0, 1, 0.3}, 0.4 * t)}; }

fs::Primitive initial(double x, double y, double z) {
  const double r2 = (x - 0.5) * (x - 0.5) + (y - 0.4) * (y - 0.4) + (z - 0.3) * (z - 0.3);
  return {1.0 + 0.2 * std::exp(-20 * r2), 0.1, 0.0, 0.05, 1.0 / 1.4 + 0.2 * std::exp(-20 * r2)};
}

constexpr double dt = 0.02;
const fs::BoundaryData bc{{1.0, 0.1, 0.0, 0.0, 1.0 / 1.4}};
constexpr fs::DualTimeParams time_params{.cfl = 2.0, .max_inner = 5, .tolerance = 1e-2};

void advance(fs::FlowRun& run, int from, int to) {
  for (int n = from; n < to; ++n) {
    (void)run.solver().wall_forces({});
    (void)run.advance(dt, pose_at(dt * (n + 1)), dt * (n + 1));
  }
}

}  // namespace

TEST(Restart, TwentyStepsEqualTenPlusCheckpointPlusTenBitForBit) {
  SharedDir dir("restart");
  fs::FlowRun straight(global_mesh(), MPI_COMM_WORLD, {}, time_params, bc, {});
  straight.solver().set_pose(pose_at(0));
  straight.solver().set_state(initial);
  advance(straight, 0, 20);

  {
    fs::FlowRun first(global_mesh(), MPI_COMM_WORLD, {}, time_params, bc, {});
    first.solver().set_pose(pose_at(0));
    first.solver().set_state(initial);
    advance(first, 0, 10);
    first.write_checkpoint(dir.path, 10 * dt);
  }
  fs::FlowRun second(global_mesh(), MPI_COMM_WORLD, {}, time_params, bc, {});
  const double t = second.read_checkpoint(dir.path);
  EXPECT_EQ(t, 10 * dt);
  EXPECT_EQ(second.solver().steps(), 10);
  advance(second, 10, 20);
  const fs::CellIdx n = straight.mesh().n_owned;
  for (int k = 0; k < 5; ++k)
    ASSERT_EQ(std::memcmp(straight.solver().conserved().c[k].data(), second.solver().conserved().c[k].data(),
                          n * sizeof(double)),
              0)
        << "component " << k;
}

TEST(Restart, CheckpointFromAnotherMeshOrRankCountIsRefused) {
  SharedDir dir("refuse");
  fs::FlowRun run(global_mesh(), MPI_COMM_WORLD, {}, time_params, bc, {});
  run.solver().set_pose({});
  run.solver().set_state(initial);
  run.write_checkpoint(dir.path, 0.0);

  const fs::Mesh other = ft::shared_test_mesh("run_other", [](const stdfs::path& p) {
    ft::write_kuhn_tetra_box(p, 1.0, 0.8, 0.6, 4, 4, 3, 0.25, "farfield", "wall_sides");
  });
  fs::FlowRun wrong_mesh(other, MPI_COMM_WORLD, {}, time_params, bc, {});
  try {
    (void)wrong_mesh.read_checkpoint(dir.path);
    FAIL() << "accepted a checkpoint of another mesh";
  } catch (const fs::CheckpointError& e) {
    EXPECT_NE(std::string(e.what()).find("another mesh"), std::string::npos) << e.what();
  }

  // The same mesh, one rank more than wrote it (a header for ranks + 1 written by hand).
  fs::CheckpointIdentity id = run.identity();
  id.ranks += 1;
  const SharedDir dir2("refuse_ranks");
  fs::write_checkpoint(dir2.path, id, run.solver(), 0.0);
  MPI_Barrier(MPI_COMM_WORLD);
  try {
    (void)run.read_checkpoint(dir2.path);
    FAIL() << "accepted a checkpoint of another rank count";
  } catch (const fs::CheckpointError& e) {
    const std::string expect = "written by " + std::to_string(id.ranks) + " ranks; this run has " + std::to_string(run.ranks());
    EXPECT_NE(std::string(e.what()).find(expect), std::string::npos) << e.what();
  }
}

TEST(Failure, BreakdownStopsEveryRankAndLeavesVtuAndCheckpoint) {
  SharedDir dir("failure");
  fs::FlowRun run(global_mesh(), MPI_COMM_WORLD, {}, time_params, bc, {.dir = dir.path});
  run.solver().set_pose({});
  run.solver().set_state([](double x, double, double) {
    return x > 0.8 ? fs::Primitive{1.0, 0, 0, 0, -0.1} : fs::Primitive{1.0, 0, 0, 0, 1.0 / 1.4};
  });
  try {
    (void)run.advance(dt, {}, dt);
    FAIL() << "expected RunFailure";
  } catch (const fs::RunFailure& e) {
    const std::string w = e.what();
    EXPECT_NE(w.find("numerical breakdown at step 1"), std::string::npos) << w;
  }
  MPI_Barrier(MPI_COMM_WORLD);
  EXPECT_TRUE(stdfs::exists(dir.path / "failure" / "flow_failure.pvtu"));
  EXPECT_TRUE(stdfs::exists(dir.path / "failure" / ("flow_failure_r" + std::to_string(run.rank()) + ".vtu")));
  EXPECT_TRUE(stdfs::exists(fs::checkpoint_file(dir.path / "failure", run.rank())));
}

TEST(Output, VtuSeriesCoversEveryCellOnceAndNamesEveryPiece) {
  SharedDir dir("vtu");
  fs::FlowRun run(global_mesh(), MPI_COMM_WORLD, {}, time_params, bc, {.dir = dir.path});
  run.solver().set_pose(pose_at(0));
  run.solver().set_state(initial);
  run.write_output(0.0);
  advance(run, 0, 2);
  run.write_output(2 * dt);
  if (world_rank() != 0) return;
  auto slurp = [](const stdfs::path& p) {
    std::ifstream f(p, std::ios::binary);
    std::stringstream s;
    s << f.rdbuf();
    return s.str();
  };
  const std::string pvd = slurp(dir.path / "flow.pvd");
  EXPECT_NE(pvd.find("flow_000000.pvtu"), std::string::npos);
  EXPECT_NE(pvd.find("flow_000002.pvtu"), std::string::npos);
  const std::string pvtu = slurp(dir.path / "flow_000002.pvtu");
  long cells = 0;
  for (int r = 0; r < run.ranks(); ++r) {
    const std::string piece = "flow_000002_r" + std::to_string(r) + ".vtu";
    ASSERT_NE(pvtu.find(piece), std::string::npos);
    const std::string v = slurp(dir.path / piece);
    std::smatch m;
    ASSERT_TRUE(std::regex_search(v, m, std::regex("NumberOfCells=\"([0-9]+)\"")));
    cells += std::stol(m[1]);
    for (const char* name : {"density", "velocity", "pressure", "Mach", "Q_criterion", "rank", "zone"})
      EXPECT_NE(v.find(std::string("Name=\"") + name + "\""), std::string::npos) << name;
  }
  EXPECT_EQ(cells, static_cast<long>(global_mesh().n_cells()));
}
