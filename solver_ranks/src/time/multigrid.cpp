// SPDX-License-Identifier: MIT
#include "time/multigrid.hpp"

#include <algorithm>

namespace flightsim::solver {

namespace {

// q_coarse = volume means of the finer cells; r_coarse = sums of the finer residuals.
void restrict_to(const CoarseLevel& level, const std::vector<double>& fine_volume, CellIdx n_fine, const Field5& q_fine,
                 const Field5& r_fine, Field5& q, Field5& r) {
  const CellIdx n = level.mesh.n_owned;
  for (int k = 0; k < 5; ++k) {
    std::fill(q.c[k].begin(), q.c[k].begin() + n, 0.0);
    std::fill(r.c[k].begin(), r.c[k].begin() + n, 0.0);
    for (CellIdx i = 0; i < n_fine; ++i) {
      const CellIdx g = level.parent[i];
      q.c[k][g] += fine_volume[i] * q_fine.c[k][i];
      r.c[k][g] += r_fine.c[k][i];
    }
    for (CellIdx g = 0; g < n; ++g) q.c[k][g] /= level.mesh.cells.volume[g];
  }
}

// The correction of finer cell i is the volume mean of (q - q0)[parent] over i and its face
// neighbours: one explicit smoothing pass of the piecewise-constant correction, so that a
// group's edge is no jump (unsmoothed, two and three levels broke down in the demo). q_fine +=
// it, cell by cell where the result is a state. `weight`: each cell's V plus its neighbours'.
void inject(const CoarseLevel& level, const Mesh& finer, const std::vector<double>& finer_volume, CellIdx n_fine,
            const std::vector<double>& weight, const Field5& q0, const Field5& q, const GasParams& gas, Field5& delta,
            Field5& q_fine) {
  auto coarse_delta = [&](int k, CellIdx i) {
    const CellIdx g = level.parent[i];
    return finer_volume[i] * (q.c[k][g] - q0.c[k][g]);
  };
  for (int k = 0; k < 5; ++k)
    for (CellIdx i = 0; i < n_fine; ++i) delta.c[k][i] = coarse_delta(k, i);
  for (FaceIdx f = 0; f < finer.faces.n_interior; ++f) {
    const CellIdx i = finer.faces.owner[f], j = finer.faces.neighbour[f];
    if (i >= n_fine || j >= n_fine) continue;
    for (int k = 0; k < 5; ++k) delta.c[k][i] += coarse_delta(k, j), delta.c[k][j] += coarse_delta(k, i);
  }
  for (CellIdx i = 0; i < n_fine; ++i) {
    const Conserved moved = gather_conserved(q_fine, i) + (1.0 / weight[i]) * gather_conserved(delta, i);
    if (admissible(to_primitive(moved, gas))) scatter(q_fine, i, moved);
  }
}

// V_i plus the volumes of its face neighbours among the owned cells.
std::vector<double> smoothing_weights(const Mesh& finer, const std::vector<double>& volume, CellIdx n) {
  std::vector<double> w(volume.begin(), volume.begin() + n);
  for (FaceIdx f = 0; f < finer.faces.n_interior; ++f) {
    const CellIdx i = finer.faces.owner[f], j = finer.faces.neighbour[f];
    if (i < n && j < n) w[i] += volume[j], w[j] += volume[i];
  }
  return w;
}

void add(Field5& r, CellIdx i, const Conserved& f, double sign) {
  r.c[0][i] += sign * f.rho, r.c[1][i] += sign * f.rho_u, r.c[2][i] += sign * f.rho_v, r.c[3][i] += sign * f.rho_w,
      r.c[4][i] += sign * f.rho_E;
}

}  // namespace

MultigridCorrection::MultigridCorrection(const Mesh& fine, const CellFaces& fine_cf, int levels)
    : levels_(build_coarse_levels(fine, fine_cf, levels)) {
  for (const CoarseLevel& level : levels_) {
    const CellIdx n = level.mesh.n_owned;
    work_.push_back({Field5(n), Field5(n), Field5(n), Field5(n), Field5(n), PrimitiveField(n), std::vector<double>(n)});
  }
  fine_volume_ = fine.cells.volume;
  n_fine_ = fine.n_owned;
  fine_ = &fine;
  delta_.emplace_back(n_fine_);
  weight_.push_back(smoothing_weights(fine, fine_volume_, n_fine_));
  for (std::size_t l = 0; l + 1 < levels_.size(); ++l) {
    const Mesh& m = levels_[l].mesh;
    delta_.emplace_back(m.n_owned);
    weight_.push_back(smoothing_weights(m, m.cells.volume, m.n_owned));
  }
}

void MultigridCorrection::update_geometry(const GridGeometry& fine_geo) {
  for (std::size_t l = 0; l < levels_.size(); ++l) update_coarse_geometry(l == 0 ? fine_geo : levels_[l - 1].geo, levels_[l]);
}

void MultigridCorrection::residual(int l, const Field5& q, bool with_forcing, const BoundaryData& bc,
                                   const RoeParams& roe, const LusgsParams& prm) {
  const CoarseLevel& level = levels_[l];
  Work& w = work_[l];
  const Mesh& m = level.mesh;
  const GridGeometry& g = level.geo;
  const CellIdx n = m.n_owned;
  for (CellIdx i = 0; i < n; ++i) w.prim.q[i] = to_primitive(gather_conserved(q, i), prm.gas);
  for (int k = 0; k < 5; ++k) std::fill(w.res.c[k].begin(), w.res.c[k].end(), 0.0);
  std::fill(w.spectral.begin(), w.spectral.end(), 0.0);
  for (FaceIdx f = 0; f < m.faces.n_interior; ++f) {
    const CellIdx i = m.faces.owner[f], j = m.faces.neighbour[f];
    const FaceFlux flux = roe_flux(w.prim.q[i], w.prim.q[j], face_frame(g, f), roe);
    add(w.res, i, flux.f, 1.0);
    add(w.res, j, flux.f, -1.0);
    w.spectral[i] += flux.max_wave_speed * g.area[f];
    w.spectral[j] += flux.max_wave_speed * g.area[f];
  }
  for (const Patch& p : m.patches)
    for (FaceIdx f = p.begin; f < p.end; ++f) {
      const CellIdx i = m.faces.owner[f];
      const FaceFrame fr = face_frame(g, f);
      const FaceFlux flux = roe_flux(w.prim.q[i], ghost_state(p.kind, f, w.prim.q[i], fr, bc, prm.gas), fr, roe);
      add(w.res, i, flux.f, 1.0);
      w.spectral[i] += flux.max_wave_speed * g.area[f];
    }
  for (int k = 0; k < 5; ++k)
    for (CellIdx i = 0; i < n; ++i) {
      w.res.c[k][i] += prm.a0_over_dt * g.volume[i] * q.c[k][i];
      if (with_forcing) w.res.c[k][i] += w.forcing.c[k][i];
    }
}

void MultigridCorrection::cycle(int l, const BoundaryData& bc, const RoeParams& roe, const LusgsParams& prm) {
  // On entry q0 and the restricted residual (in forcing) are set; forcing becomes P_l here.
  Work& w = work_[l];
  const CoarseLevel& level = levels_[l];
  const CellIdx n = level.mesh.n_owned;
  Field5& restricted = w.forcing;
  residual(l, w.q0, false, bc, roe, prm);  // R*_l(q0), its primitives and spectral radii
  for (int k = 0; k < 5; ++k)
    for (CellIdx i = 0; i < n; ++i) {
      const double r = restricted.c[k][i];
      w.forcing.c[k][i] = r - w.res.c[k][i];  // P_l
      w.res.c[k][i] = r;                       // R*_l(q0) + P_l
    }
  lusgs_update(level.mesh, level.geo, *level.cell_faces, w.prim, w.spectral, w.res, prm, w.dq);
  for (int k = 0; k < 5; ++k)
    for (CellIdx i = 0; i < n; ++i) w.q.c[k][i] = w.q0.c[k][i] + w.dq.c[k][i];
  if (static_cast<std::size_t>(l + 1) < levels_.size()) {
    residual(l, w.q, true, bc, roe, prm);
    Work& below = work_[l + 1];
    restrict_to(levels_[l + 1], level.mesh.cells.volume, n, w.q, w.res, below.q0, below.forcing);
    cycle(l + 1, bc, roe, prm);
    inject(levels_[l + 1], level.mesh, level.mesh.cells.volume, n, weight_[l + 1], below.q0, below.q, prm.gas,
           delta_[l + 1], w.q);
  }
}

void MultigridCorrection::correct(const Field5& fine_res, const BoundaryData& bc, const RoeParams& roe,
                                  const LusgsParams& prm, Field5& q) {
  if (levels_.empty()) return;
  Work& top = work_[0];
  restrict_to(levels_[0], fine_volume_, n_fine_, q, fine_res, top.q0, top.forcing);
  cycle(0, bc, roe, prm);
  inject(levels_[0], *fine_, fine_volume_, n_fine_, weight_[0], top.q0, top.q, prm.gas, delta_[0], q);
}

}  // namespace flightsim::solver
