// SPDX-License-Identifier: MIT
#pragma once
// Checks the moving-zone tests share: how far a flow strayed from a uniform state, how far an
// interface's ghost states are from a field at the faces, and how far a partitioned run's
// field is from the serial one.
#include "time/flow_solver.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <span>
#include <string_view>
#include <vector>

namespace flightsim::solver::testing {

// The largest deviation of any owned cell's primitive state from q.
inline double max_deviation_from(const FlowSolver& solver, const Primitive& q) {
  double worst = 0.0;
  for (CellIdx i = 0; i < solver.mesh().n_owned; ++i) {
    const Primitive w = solver.primitive(i);
    worst = std::max({worst, std::abs(w.rho - q.rho), std::abs(w.u - q.u), std::abs(w.v - q.v), std::abs(w.w - q.w),
                      std::abs(w.p - q.p)});
  }
  return worst;
}

// Mean |ghost density - field at the face| over the interface faces of the patches whose names
// hold `part` (all interfaces for an empty one); ghost per boundary face.
inline double mean_ghost_error(const Mesh& mesh, const GridGeometry& geo, std::span<const Primitive> ghost,
                               const std::function<double(double, double, double)>& field, std::string_view part = {}) {
  double mean = 0.0;
  std::size_t n = 0;
  for (const Patch& p : mesh.patches)
    if (p.kind == BoundaryKind::interface && p.name.find(part) != std::string::npos)
      for (FaceIdx f = p.begin; f < p.end; ++f, ++n)
        mean += std::abs(ghost[f - mesh.faces.n_interior].rho - field(geo.fx[f], geo.fy[f], geo.fz[f]));
  return n > 0 ? mean / static_cast<double>(n) : 0.0;
}

// A partitioned run's gathered conserved field (5 per global cell) against the serial run's:
// max |q_N - q_1| / max |q_1|, and how far the serial density moved from `initial`.
struct SerialComparison {
  double relative_difference = 0.0, density_change = 0.0;
};
inline SerialComparison compare_with_serial(const Mesh& global, const std::vector<double>& q_par, const FlowSolver& serial,
                                            const std::function<Primitive(double, double, double)>& initial) {
  double scale = 0.0, diff = 0.0, change = 0.0;
  for (CellIdx c = 0; c < global.n_cells(); ++c) {
    for (int k = 0; k < 5; ++k) {
      const double s = serial.conserved().c[k][c];
      scale = std::max(scale, std::abs(s));
      diff = std::max(diff, std::abs(q_par[5 * c + k] - s));
    }
    change = std::max(change,
                      std::abs(serial.conserved().c[0][c] - initial(global.cells.cx[c], global.cells.cy[c], global.cells.cz[c]).rho));
  }
  return {diff / scale, change};
}

}  // namespace flightsim::solver::testing
