// SPDX-License-Identifier: MIT
// The walls' loads need only the walls' cells' gradients, so FlowSolver::wall_forces computes
// those alone (lsq_sums_of_cells, limit_gradients_of_cells). They must be the whole-mesh
// passes' gradients bit for bit, for both least-squares stencils, limited (Barth-Jespersen and
// Venkatakrishnan) and not, on a jittered tetrahedral box with a wall and a far field in a
// flow with a steep front (so that the limiter acts).
#include "assembly/gradient_limiter.hpp"
#include "assembly/least_squares.hpp"
#include "mesh/gmsh_reader.hpp"
#include "support/test_meshes.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <algorithm>
#include <cstring>
#include <vector>

namespace fs = flightsim::solver;
namespace ft = flightsim::solver::testing;

namespace {

bool same_bits(const fs::PrimitiveGradient& a, const fs::PrimitiveGradient& b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}

struct Case {
  bool nodes;
  bool limited;
  fs::LimiterKind limiter;
};

}  // namespace

TEST(GradientsOfCells, AreTheWholeMeshPassesGradientsBitForBit) {
  ft::TempMesh file("cells_grad");
  ft::write_kuhn_tetra_box(file.path(), 1.0, 0.8, 0.6, 6, 5, 4, 0.25, "farfield", "wall_floor");
  const fs::Mesh mesh = fs::load_gmsh_mesh(file.path());
  const fs::GridGeometry geo = fs::make_static_geometry(mesh);
  const fs::CellFaces cf(mesh, geo);
  const fs::NodeStencil stencil(mesh);
  fs::PrimitiveField prim(mesh.n_cells());
  for (fs::CellIdx i = 0; i < mesh.n_cells(); ++i) {
    const double x = geo.cx[i], y = geo.cy[i], z = geo.cz[i];
    const double front = std::tanh(12.0 * (x + 0.3 * y - 0.5));  // a steep front: the limiter clips
    fs::scatter(prim, i, fs::Primitive{1.0 + 0.2 * front, 0.3 + 0.1 * y, -0.1 * z, 0.05 * x, 0.7 + 0.15 * front});
  }
  const fs::BoundaryData bc{{1.0, 0.4, 0.0, 0.0, 1.0 / 1.4}};
  const fs::GasParams gas{1.4};
  // Every third owned cell, and every cell with a boundary face (the walls' case).
  std::vector<fs::CellIdx> cells;
  for (fs::CellIdx i = 0; i < mesh.n_owned; ++i) {
    bool boundary = i % 3 == 0;
    for (std::uint32_t k = cf.offset[i]; k < cf.offset[i + 1]; ++k) boundary |= cf.across[k] == fs::CellFaces::boundary;
    if (boundary) cells.push_back(i);
  }
  ASSERT_GT(cells.size(), 100u);
  for (const Case c : {Case{false, true, fs::LimiterKind::barth_jespersen}, Case{false, false, {}},
                       Case{true, true, fs::LimiterKind::venkatakrishnan}, Case{true, false, {}},
                       Case{false, true, fs::LimiterKind::venkatakrishnan}}) {
    fs::LsqMatrices lsq(mesh.n_cells(), mesh.faces.n_interior);
    if (c.nodes) fs::update_lsq_matrices(mesh, geo, stencil, lsq);
    else fs::update_lsq_matrices(mesh, geo, lsq);
    const fs::LimiterParams limiter{c.limiter, 0.3};
    // The whole-mesh passes, as FlowSolver::compute_gradients takes them.
    fs::GradientField whole(mesh.n_cells());
    whole.fill_zero();
    if (c.nodes) fs::lsq_add_stencil(mesh, geo, stencil, prim, whole);
    else fs::lsq_add_interior(mesh, lsq, prim, 0, mesh.faces.n_interior, whole);
    fs::lsq_add_boundary(mesh, geo, prim, bc, gas, whole);
    fs::GradientField unlimited = whole;
    fs::lsq_solve(mesh, lsq, unlimited);
    if (c.limited) fs::limit_gradients(mesh, geo, prim, bc, gas, cf, limiter, whole, &lsq);
    else whole = unlimited;
    // The listed cells alone, into a field holding something else.
    fs::GradientField some(mesh.n_cells());
    for (auto& g : some.g) g.rho = {7.0, 7.0, 7.0};
    fs::lsq_sums_of_cells(mesh, geo, lsq, cf, c.nodes ? &stencil : nullptr, prim, bc, gas, cells, some);
    if (c.limited) fs::limit_gradients_of_cells(mesh, geo, prim, bc, gas, cf, limiter, cells, some, &lsq);
    else fs::lsq_solve_cells(lsq, cells, some);
    std::size_t differ = 0, clipped = 0;
    for (const fs::CellIdx i : cells) {
      differ += !same_bits(whole.g[i], some.g[i]);
      clipped += !same_bits(whole.g[i], unlimited.g[i]);
    }
    EXPECT_EQ(differ, 0u) << "nodes " << c.nodes << ", limited " << c.limited;
    if (c.limited) {
      EXPECT_GT(clipped, cells.size() / 10) << "the limiter must act for the case to mean something";
    }
    EXPECT_EQ(some.g[1].rho.x == 7.0, std::find(cells.begin(), cells.end(), 1) == cells.end());  // others untouched
  }
}
