// SPDX-License-Identifier: MIT
#include "support/stretched_box.hpp"

#include <algorithm>
#include <cmath>

namespace flightsim::solver::testing {

namespace {

// Steps of h, h ratio, ... from 0 until `length` is covered, scaled to end exactly at it.
std::vector<double> growing_steps(double length, double h, double ratio) {
  std::vector<double> steps;
  double covered = 0.0, step = h;
  while (covered + 0.5 * step < length) steps.push_back(step *= ratio), covered += step;
  if (steps.empty()) steps.push_back(length), covered = length;
  for (double& s : steps) s *= length / covered;
  return steps;
}

}  // namespace

std::vector<double> stretched_coordinates(double lo, double core_lo, double core_hi, double hi, double h, double ratio) {
  std::vector<double> x;
  const auto below = growing_steps(core_lo - lo, h, ratio);
  double at = core_lo;
  for (const double s : below) at -= s, x.push_back(at);
  std::reverse(x.begin(), x.end());
  if (!x.empty()) x.front() = lo;  // exact end
  const int n_core = std::max(1, static_cast<int>(std::lround((core_hi - core_lo) / h)));
  for (int i = 0; i <= n_core; ++i) x.push_back(core_lo + (core_hi - core_lo) * i / n_core);
  at = core_hi;
  for (const double s : growing_steps(hi - core_hi, h, ratio)) at += s, x.push_back(at);
  x.back() = hi;
  return x;
}

RawMesh hex_grid(const std::vector<double>& x, const std::vector<double>& y, const std::vector<double>& z) {
  RawMesh raw;
  const std::size_t nx = x.size(), ny = y.size(), nz = z.size();
  const auto node = [&](std::size_t i, std::size_t j, std::size_t k) { return static_cast<NodeIdx>((k * ny + j) * nx + i); };
  for (std::size_t k = 0; k < nz; ++k)
    for (std::size_t j = 0; j < ny; ++j)
      for (std::size_t i = 0; i < nx; ++i) raw.nodes.x.push_back(x[i]), raw.nodes.y.push_back(y[j]), raw.nodes.z.push_back(z[k]);
  std::size_t tag = 1;
  for (std::size_t k = 0; k + 1 < nz; ++k)
    for (std::size_t j = 0; j + 1 < ny; ++j)
      for (std::size_t i = 0; i + 1 < nx; ++i)
        raw.cells.push_back({CellShape::hexa, tag++,
                             {node(i, j, k), node(i + 1, j, k), node(i + 1, j + 1, k), node(i, j + 1, k),
                              node(i, j, k + 1), node(i + 1, j, k + 1), node(i + 1, j + 1, k + 1), node(i, j + 1, k + 1)}});
  RawBoundaryGroup far{"farfield", {}};
  const auto quad = [&](NodeIdx a, NodeIdx b, NodeIdx c, NodeIdx d) { far.faces.push_back({4, {a, b, c, d}}); };
  for (std::size_t j = 0; j + 1 < ny; ++j)
    for (std::size_t k = 0; k + 1 < nz; ++k) {
      quad(node(0, j, k), node(0, j + 1, k), node(0, j + 1, k + 1), node(0, j, k + 1));
      quad(node(nx - 1, j, k), node(nx - 1, j + 1, k), node(nx - 1, j + 1, k + 1), node(nx - 1, j, k + 1));
    }
  for (std::size_t i = 0; i + 1 < nx; ++i)
    for (std::size_t k = 0; k + 1 < nz; ++k) {
      quad(node(i, 0, k), node(i + 1, 0, k), node(i + 1, 0, k + 1), node(i, 0, k + 1));
      quad(node(i, ny - 1, k), node(i + 1, ny - 1, k), node(i + 1, ny - 1, k + 1), node(i, ny - 1, k + 1));
    }
  for (std::size_t i = 0; i + 1 < nx; ++i)
    for (std::size_t j = 0; j + 1 < ny; ++j) {
      quad(node(i, j, 0), node(i + 1, j, 0), node(i + 1, j + 1, 0), node(i, j + 1, 0));
      quad(node(i, j, nz - 1), node(i + 1, j, nz - 1), node(i + 1, j + 1, nz - 1), node(i, j + 1, nz - 1));
    }
  raw.groups.push_back(std::move(far));
  return raw;
}

}  // namespace flightsim::solver::testing
