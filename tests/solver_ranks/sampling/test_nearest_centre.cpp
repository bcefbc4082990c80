// SPDX-License-Identifier: MIT
// The k-d tree of the viewer's lattice finds what a search of every centre finds: the same
// squared distance (to an ulp: see below) and the nearest cell or one as near. On a
// box of unjittered Kuhn tetrahedra (whose centres tie with many lattice points) and a jittered
// one, at lattice points, random points and points outside the box, over all cells and over a
// subset.
#include "mesh/gmsh_reader.hpp"
#include "sampling/nearest_centre.hpp"
#include "support/test_meshes.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numeric>
#include <random>

namespace fs = flightsim::solver;
namespace ft = flightsim::solver::testing;

namespace {

double squared(const fs::Mesh& m, fs::CellIdx e, const flightsim::Vec3& x) {
  const double dx = m.cells.cx[e] - x.x, dy = m.cells.cy[e] - x.y, dz = m.cells.cz[e] - x.z;
  return dx * dx + dy * dy + dz * dz;
}

std::pair<double, fs::CellIdx> brute_force(const fs::Mesh& m, std::span<const fs::CellIdx> cells, const flightsim::Vec3& x) {
  double best = std::numeric_limits<double>::infinity();
  fs::CellIdx cell = 0;
  for (const fs::CellIdx e : cells) {
    const double d = squared(m, e, x);
    if (d < best || (d == best && e < cell)) best = d, cell = e;
  }
  return {best, cell};
}

}  // namespace

TEST(NearestCentre, FindsWhatASearchOfEveryCentreFindsTiesIncluded) {
  for (const double jitter : {0.0, 0.3}) {
    ft::TempMesh file("nearest_centre");
    ft::write_kuhn_tetra_box(file.path(), 1.0, 0.75, 0.5, 8, 6, 4, jitter, "farfield");
    const fs::Mesh mesh = fs::load_gmsh_mesh(file.path());
    std::vector<fs::CellIdx> all(mesh.n_cells()), some;
    std::iota(all.begin(), all.end(), fs::CellIdx{0});
    for (fs::CellIdx i = 0; i < mesh.n_cells(); i += 7) some.push_back(i);
    std::vector<flightsim::Vec3> points;
    for (int k = 0; k <= 8; ++k)
      for (int j = 0; j <= 12; ++j)
        for (int i = 0; i <= 16; ++i) points.push_back({i / 16.0, j * 0.75 / 12.0, k * 0.5 / 8.0});  // ties
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-0.3, 1.3);
    for (int n = 0; n < 2000; ++n) points.push_back({u(rng), 0.75 * u(rng), 0.5 * u(rng)});  // some outside
    for (const auto* cells : {&all, &some}) {
      const fs::NearestCentre tree(mesh, *cells);
      std::size_t wrong = 0, ties = 0;
      for (const flightsim::Vec3& x : points) {
        const auto want = brute_force(mesh, *cells, x), got = tree.nearest(x);
        // The library's kernels may fuse the multiply-adds of the squared distance (built for
        // the building CPU), this test's do not: the same cell or an equally near one, the
        // same distance to an ulp.
        const double tol = 4e-16 * want.first + 1e-300;
        wrong += std::abs(got.first - want.first) > tol || std::abs(squared(mesh, got.second, x) - want.first) > tol;
        std::size_t at_best = 0;
        for (const fs::CellIdx e : *cells) {
          at_best += std::abs(squared(mesh, e, x) - want.first) <= 4e-16 * want.first;
        }
        ties += at_best > 1;
      }
      EXPECT_EQ(wrong, 0u) << "jitter " << jitter << ", " << cells->size() << " cells";
      if (jitter == 0.0 && cells == &all) EXPECT_GT(ties, 100u);  // the tie-break was exercised
    }
  }
  const fs::Mesh none_mesh;
  EXPECT_EQ(fs::NearestCentre(none_mesh, {}).nearest({0, 0, 0}).first, std::numeric_limits<double>::infinity());
}
