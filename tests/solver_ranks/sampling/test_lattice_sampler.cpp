// SPDX-License-Identifier: MIT
// The viewer's lattice (issue 8, field_slice): every point takes its nearest cell's values,
// the Q-criterion of a linear velocity field is exact away from the boundary, and 1, 2 and 3
// ranks give the serial lattice (the flow values bit for bit; Q to round-off, as the ranks sum
// a cell's gradient over its faces in another order).
#include "parallel/distribute.hpp"
#include "sampling/lattice_sampler.hpp"
#include "support/mpi_test_mesh.hpp"
#include "time/flow_solver.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace fs = flightsim::solver;
namespace ft = flightsim::solver::testing;

namespace {

const fs::Mesh& global_mesh() {
  static const fs::Mesh m = ft::shared_test_mesh("lattice_box", [](const std::filesystem::path& p) {
    ft::write_kuhn_tetra_box(p, 1.0, 0.8, 0.6, 10, 8, 6, 0.25, "farfield");
  });
  return m;
}

// u = u0 + G x: Q = -G_ij G_ji / 2 everywhere.
constexpr double G[3][3] = {{0.02, 0.05, -0.01}, {-0.04, -0.03, 0.02}, {0.01, 0.03, 0.01}};
fs::Primitive linear(double x, double y, double z) {
  return {1.0, 0.1 + G[0][0] * x + G[0][1] * y + G[0][2] * z, G[1][0] * x + G[1][1] * y + G[1][2] * z,
          G[2][0] * x + G[2][1] * y + G[2][2] * z, 1.0 / 1.4 + 0.01 * x};
}
double exact_q() {
  double s = 0.0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) s += G[i][j] * G[j][i];
  return -0.5 * s;
}

const fs::LatticeGeometry lattice{{0.05, 0.05, 0.05}, {0.9 / 17, 0.7 / 13, 0.5 / 9}, {18, 14, 10}};
const fs::RigidPose pose{{0.3, 0.1, -0.2}, fs::axis_angle({0.2, 1.0, 0.1}, 0.7)};

std::vector<double> sample(const fs::Mesh& m, fs::Exchange* ex, const fs::LatticeGeometry& where = lattice) {
  fs::FlowSolver solver(m, {}, {}, fs::BoundaryData{linear(0, 0, 0)}, ex);
  solver.set_pose(fs::RigidPose{});
  solver.set_state(linear);
  fs::LatticeSampler s(m, where, ex);
  s.sample(solver.conserved(), solver.gas(), pose, solver.state_gradients());
  return s.values();
}

using ft::world_rank;

}  // namespace

TEST(LatticeSampler, PointsTakeTheNearestCellAndLinearFlowHasExactQ) {
  const fs::Mesh& m = global_mesh();
  const std::vector<double> v = sample(m, nullptr);
  const std::size_t n = lattice.size();
  const fs::Rotation r = fs::rotation_of(pose.attitude);
  int interior = 0;
  for (int k = 0; k < lattice.dims[2]; ++k)
    for (int j = 0; j < lattice.dims[1]; ++j)
      for (int i = 0; i < lattice.dims[0]; ++i) {
        const std::size_t p = (static_cast<std::size_t>(k) * lattice.dims[1] + j) * lattice.dims[0] + i;
        const flightsim::Vec3 x{lattice.origin.x + i * lattice.spacing.x, lattice.origin.y + j * lattice.spacing.y,
                         lattice.origin.z + k * lattice.spacing.z};
        double best = 1e300;
        fs::CellIdx c = 0;
        for (fs::CellIdx e = 0; e < m.n_owned; ++e) {
          const double d = std::pow(m.cells.cx[e] - x.x, 2) + std::pow(m.cells.cy[e] - x.y, 2) + std::pow(m.cells.cz[e] - x.z, 2);
          if (d < best) best = d, c = e;
        }
        const fs::Primitive w = linear(m.cells.cx[c], m.cells.cy[c], m.cells.cz[c]);
        const flightsim::Vec3 u{w.u, w.v, w.w};
        ASSERT_NEAR(v[p], flightsim::norm(u), 1e-14) << p;
        ASSERT_NEAR(v[1 * n + p], r.r0.x * u.x + r.r1.x * u.y + r.r2.x * u.z, 1e-14);  // body axes
        ASSERT_NEAR(v[4 * n + p], w.p, 1e-14);
        const bool inside = m.cells.cx[c] > 0.15 && m.cells.cx[c] < 0.85 && m.cells.cy[c] > 0.15 && m.cells.cy[c] < 0.65 &&
                            m.cells.cz[c] > 0.15 && m.cells.cz[c] < 0.45;
        if (!inside) continue;
        ++interior;
        ASSERT_NEAR(v[5 * n + p], exact_q(), 1e-12) << "Q at point " << p;
      }
  EXPECT_GT(interior, 100);
}

TEST(LatticeSampler, RanksGiveTheSerialLattice) {
  const fs::Mesh& g = global_mesh();
  fs::RankMesh rm = fs::distribute_mesh(g, MPI_COMM_WORLD);
  const std::vector<double> par = sample(rm.mesh, rm.exchange.get());
  if (world_rank() != 0) return;
  const std::vector<double> ser = sample(g, nullptr);
  ASSERT_EQ(par.size(), ser.size());
  const std::size_t n = lattice.size();
  std::size_t differ = 0;
  double q_diff = 0.0;
  for (std::size_t p = 0; p < 5 * n; ++p) differ += par[p] != ser[p];
  for (std::size_t p = 5 * n; p < 6 * n; ++p) q_diff = std::max(q_diff, std::abs(par[p] - ser[p]));
  EXPECT_EQ(differ, 0u);
  EXPECT_LE(q_diff, 1e-15);  // Q is about 1e-3 here
}

// A plane through a layer of the volume lattice, with the volume's points along it, is that
// layer bit for bit, on any number of ranks; a finer plane has the volume's extent.
TEST(LatticeSampler, PlaneThroughALayerIsThatLayerOfTheVolume) {
  const fs::Mesh& g = global_mesh();
  fs::RankMesh rm = fs::distribute_mesh(g, MPI_COMM_WORLD);
  for (int axis = 0; axis < 3; ++axis) {
    const int layer = lattice.dims[axis] / 2, a1 = axis == 0 ? 1 : 0, a2 = axis == 2 ? 1 : 2;
    const double origin[3] = {lattice.origin.x, lattice.origin.y, lattice.origin.z};
    const double spacing[3] = {lattice.spacing.x, lattice.spacing.y, lattice.spacing.z};
    const fs::LatticeGeometry plane =
        fs::plane_lattice(lattice, axis, origin[axis] + layer * spacing[axis], {lattice.dims[a1], lattice.dims[a2]});
    ASSERT_EQ(plane.dims[axis], 1);
    const std::vector<double> on_plane = sample(rm.mesh, rm.exchange.get(), plane);
    const std::vector<double> volume = sample(rm.mesh, rm.exchange.get());
    std::size_t differ = 0;
    for (int q = 0; q < 6; ++q)
      for (int j = 0; j < lattice.dims[a2]; ++j)
        for (int i = 0; i < lattice.dims[a1]; ++i) {
          int p[3];
          p[axis] = layer, p[a1] = i, p[a2] = j;
          const std::size_t in_volume = static_cast<std::size_t>(p[0] + lattice.dims[0] * (p[1] + lattice.dims[1] * p[2]));
          const std::size_t in_plane = static_cast<std::size_t>(i + lattice.dims[a1] * j);
          differ += on_plane[q * plane.size() + in_plane] != volume[q * lattice.size() + in_volume];
        }
    EXPECT_EQ(differ, 0u) << "axis " << axis;
    const fs::LatticeGeometry fine = fs::plane_lattice(lattice, axis, origin[axis], {4 * lattice.dims[a1], 4 * lattice.dims[a2]});
    const double fine_spacing[3] = {fine.spacing.x, fine.spacing.y, fine.spacing.z};
    EXPECT_NEAR(fine_spacing[a1] * (fine.dims[a1] - 1), spacing[a1] * (lattice.dims[a1] - 1), 1e-14);
    EXPECT_NEAR(fine_spacing[a2] * (fine.dims[a2] - 1), spacing[a2] * (lattice.dims[a2] - 1), 1e-14);
  }
}
