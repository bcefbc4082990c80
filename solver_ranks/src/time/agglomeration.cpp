// SPDX-License-Identifier: MIT
#include "time/agglomeration.hpp"

#include <algorithm>
#include <cmath>
#include <unordered_map>

namespace flightsim::solver {

namespace {

constexpr CellIdx unassigned = ~CellIdx{0};
constexpr std::size_t target_group = 8;

// Groups of owned cells: a seed (in the level's own order, which keeps groups compact on an
// RCM-ordered mesh), its unassigned neighbours, then theirs until the group has `target_group`
// cells; a cell left alone joins its smallest neighbouring group.
std::vector<CellIdx> agglomerate(CellIdx n, const CellFaces& cf, CellIdx& n_groups) {
  std::vector<CellIdx> group(n, unassigned);
  std::vector<std::size_t> size;
  std::vector<CellIdx> members;
  n_groups = 0;
  for (CellIdx seed = 0; seed < n; ++seed) {
    if (group[seed] != unassigned) continue;
    const CellIdx g = n_groups++;
    members.assign(1, seed);
    group[seed] = g;
    for (std::size_t m = 0; m < members.size() && members.size() < target_group; ++m)
      for (std::uint32_t k = cf.offset[members[m]]; k < cf.offset[members[m] + 1] && members.size() < target_group; ++k) {
        const CellIdx j = cf.across[k];
        if (j >= n || group[j] != unassigned) continue;  // boundary marker, halo, taken
        group[j] = g;
        members.push_back(j);
      }
    size.push_back(members.size());
  }
  // Singletons join a neighbouring group (the smallest), if they have one.
  std::vector<CellIdx> renumber(n_groups);
  std::vector<bool> gone(n_groups, false);
  for (CellIdx i = 0; i < n; ++i) {
    const CellIdx g = group[i];
    if (size[g] != 1) continue;
    CellIdx best = unassigned;
    for (std::uint32_t k = cf.offset[i]; k < cf.offset[i + 1]; ++k) {
      const CellIdx j = cf.across[k];
      if (j >= n || group[j] == g) continue;
      if (best == unassigned || size[group[j]] < size[best]) best = group[j];
    }
    if (best == unassigned) continue;
    group[i] = best;
    ++size[best];
    size[g] = 0;
    gone[g] = true;
  }
  CellIdx next = 0;
  for (CellIdx g = 0; g < n_groups; ++g) renumber[g] = gone[g] ? unassigned : next++;
  for (CellIdx i = 0; i < n; ++i) group[i] = renumber[group[i]];
  n_groups = next;
  return group;
}

// The coarse level over a finer one given as its mesh (faces, patches, owned cells) and the
// groups of its owned cells.
CoarseLevel make_level(const Mesh& finer, std::vector<CellIdx> group, CellIdx n_groups) {
  CoarseLevel level;
  level.parent = std::move(group);
  const std::vector<CellIdx>& parent = level.parent;
  const FaceSoA& F = finer.faces;
  const CellIdx n_fine = finer.n_owned;
  Mesh& m = level.mesh;
  m.cells.volume.assign(n_groups, 0.0);
  m.n_owned = n_groups;
  // Interior coarse faces: one per pair of neighbouring groups, from finer interior faces
  // between owned cells of different groups.
  std::unordered_map<std::uint64_t, FaceIdx> pair_face;
  std::vector<std::vector<std::pair<FaceIdx, signed char>>> lists;
  for (FaceIdx f = 0; f < F.n_interior; ++f) {
    const CellIdx i = F.owner[f], j = F.neighbour[f];
    if (i >= n_fine || j >= n_fine) continue;  // a halo cell: held by the forcing
    const CellIdx a = parent[i], b = parent[j];
    if (a == b) continue;
    const CellIdx lo = std::min(a, b), hi = std::max(a, b);
    const std::uint64_t key = (static_cast<std::uint64_t>(lo) << 32) | hi;
    auto [it, added] = pair_face.try_emplace(key, static_cast<FaceIdx>(lists.size()));
    if (added) {
      lists.emplace_back();
      m.faces.owner.push_back(lo);
      m.faces.neighbour.push_back(hi);
    }
    lists[it->second].emplace_back(f, a == lo ? 1 : -1);
  }
  m.faces.n_interior = m.faces.n_inner = static_cast<FaceIdx>(lists.size());
  // Boundary faces: every finer wall and far-field face, in patches of the finer level's.
  for (const Patch& p : finer.patches) {
    if (p.kind == BoundaryKind::interface) continue;  // held by the forcing
    const FaceIdx begin = static_cast<FaceIdx>(m.faces.owner.size());
    for (FaceIdx f = p.begin; f < p.end; ++f) {
      if (F.owner[f] >= n_fine) continue;
      m.faces.owner.push_back(parent[F.owner[f]]);
      lists.push_back({{f, 1}});
    }
    m.patches.push_back({p.name, p.kind, begin, static_cast<FaceIdx>(m.faces.owner.size())});
  }
  level.finer_offset.assign(1, 0);
  for (const auto& l : lists) {
    for (const auto& [f, s] : l) level.finer_face.push_back(f), level.finer_sign.push_back(s);
    level.finer_offset.push_back(static_cast<std::uint32_t>(level.finer_face.size()));
  }
  const FaceIdx nf = m.n_faces();
  GridGeometry& g = level.geo;
  for (auto* v : {&g.nx, &g.ny, &g.nz, &g.area, &g.vn_grid}) v->assign(nf, 0.0);
  g.volume.assign(n_groups, 0.0);
  g.owner_offset.assign(nf, Vec3{});  // first order: no MUSCL offsets (CellFaces copies them)
  g.neighbour_offset.assign(m.faces.n_interior, Vec3{});
  return level;
}

}  // namespace

std::vector<CoarseLevel> build_coarse_levels(const Mesh& fine, const CellFaces& fine_cf, int max_levels,
                                             CellIdx min_cells) {
  std::vector<CoarseLevel> levels;
  const Mesh* finer = &fine;
  const CellFaces* finer_cf = &fine_cf;
  for (int l = 0; l < max_levels; ++l) {
    CellIdx n_groups = 0;
    std::vector<CellIdx> group = agglomerate(finer->n_owned, *finer_cf, n_groups);
    if (n_groups < min_cells || n_groups == finer->n_owned) break;
    CoarseLevel level = make_level(*finer, std::move(group), n_groups);
    const std::vector<double>& fine_volume = l == 0 ? fine.cells.volume : levels.back().mesh.cells.volume;
    for (CellIdx i = 0; i < finer->n_owned; ++i) level.mesh.cells.volume[level.parent[i]] += fine_volume[i];
    level.geo.volume = level.mesh.cells.volume;
    level.cell_faces.emplace(level.mesh, level.geo);
    levels.push_back(std::move(level));
    finer = &levels.back().mesh;
    finer_cf = &*levels.back().cell_faces;
  }
  return levels;
}

void update_coarse_geometry(const GridGeometry& finer, CoarseLevel& level) {
  GridGeometry& g = level.geo;
  for (FaceIdx c = 0; c + 1 < level.finer_offset.size(); ++c) {
    double sx = 0.0, sy = 0.0, sz = 0.0, swept = 0.0;
    for (std::uint32_t k = level.finer_offset[c]; k < level.finer_offset[c + 1]; ++k) {
      const FaceIdx f = level.finer_face[k];
      const double s = level.finer_sign[k] * finer.area[f];
      sx += s * finer.nx[f], sy += s * finer.ny[f], sz += s * finer.nz[f];
      swept += s * finer.vn_grid[f];
    }
    const double area = std::sqrt(sx * sx + sy * sy + sz * sz);
    const double inv = area > 0.0 ? 1.0 / area : 0.0;
    g.nx[c] = sx * inv, g.ny[c] = sy * inv, g.nz[c] = sz * inv;
    g.area[c] = area;
    g.vn_grid[c] = swept * inv;
  }
}

}  // namespace flightsim::solver
