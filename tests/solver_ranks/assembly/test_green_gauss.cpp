// SPDX-License-Identifier: MIT
#include "assembly/least_squares.hpp"
#include "assembly/residual.hpp"
#include "mesh/gmsh_reader.hpp"
#include "support/test_meshes.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace fs = flightsim::solver;
namespace ft = flightsim::solver::testing;

namespace {

// Largest error of the density and pressure gradients against the exact ones, over the cells
// with depth[i] >= min_depth (depth 0: has a boundary face; 1: next to such a cell; ...).
double gradient_error(const fs::GradientField& g, const std::vector<int>& depth, int min_depth,
                      const flightsim::Vec3& grad_rho, const flightsim::Vec3& grad_p) {
  double e = 0.0;
  for (fs::CellIdx i = 0; i < depth.size(); ++i) {
    if (depth[i] < min_depth) continue;
    e = std::max({e, flightsim::norm(g.g[i].rho - grad_rho), flightsim::norm(g.g[i].p - grad_p)});
  }
  return e;
}

std::vector<int> boundary_depth(const fs::Mesh& m) {
  std::vector<int> depth(m.n_cells(), 1 << 20);
  for (fs::FaceIdx f = m.faces.n_interior; f < m.n_faces(); ++f) depth[m.faces.owner[f]] = 0;
  for (int sweep = 0; sweep < 3; ++sweep)
    for (fs::FaceIdx f = 0; f < m.faces.n_interior; ++f) {
      int& a = depth[m.faces.owner[f]];
      int& b = depth[m.faces.neighbour[f]];
      a = std::min(a, b + 1), b = std::min(b, a + 1);
    }
  return depth;
}

}  // namespace

TEST(Gradients, LinearFieldsAreExactWithLeastSquaresAndCorrectedGreenGaussOnJitteredTetrahedra) {
  ft::TempMesh file("gg");
  ft::write_kuhn_tetra_box(file.path(), 1.0, 1.0, 1.0, 6, 6, 6, 0.25, "wall");
  const fs::Mesh mesh = fs::load_gmsh_mesh(file.path());
  const fs::GridGeometry geo = fs::make_static_geometry(mesh);
  // Linear density and pressure at rest. Ghost values at the boundary are not linear, so the
  // exactness is checked away from it: least squares in cells without a boundary face, the
  // corrected Green-Gauss (which also uses the neighbours' gradients) one layer further in.
  const std::vector<int> depth = boundary_depth(mesh);
  const flightsim::Vec3 grad_rho{0.3, -0.2, 0.1}, grad_p{-0.05, 0.12, 0.07};
  fs::PrimitiveField prim(mesh.n_cells());
  for (fs::CellIdx i = 0; i < mesh.n_cells(); ++i) {
    const flightsim::Vec3 x{geo.cx[i], geo.cy[i], geo.cz[i]};
    fs::scatter(prim, i, fs::Primitive{1.0 + flightsim::dot(grad_rho, x), 0.0, 0.0, 0.0, 0.7 + flightsim::dot(grad_p, x)});
  }
  const fs::BoundaryData bc{{1.0, 0, 0, 0, 1.0 / 1.4}};
  fs::GradientField g(mesh.n_cells()), lsq_grad(mesh.n_cells());
  fs::green_gauss_gradients(mesh, geo, prim, bc, {1.4}, nullptr, g);
  const double plain = gradient_error(g, depth, 2, grad_rho, grad_p);
  fs::LsqMatrices lsq(mesh.n_cells());
  fs::update_lsq_matrices(mesh, geo, lsq);
  fs::least_squares_gradients(mesh, geo, lsq, prim, bc, {1.4}, lsq_grad);
  const double ls = gradient_error(lsq_grad, depth, 1, grad_rho, grad_p);
  fs::green_gauss_gradients(mesh, geo, prim, bc, {1.4}, &lsq_grad, g);
  const double corrected = gradient_error(g, depth, 2, grad_rho, grad_p);
  std::printf("max gradient error: green-gauss %.3e, least squares %.3e, corrected green-gauss %.3e\n", plain, ls,
              corrected);
  EXPECT_GT(plain, 1e-2);  // plain Green-Gauss is inconsistent on this mesh ...
  EXPECT_LT(ls, 1e-12);    // ... least squares and the corrected form are exact
  EXPECT_LT(corrected, 1e-12);
}
