// SPDX-License-Identifier: MIT
#include "sampling/nearest_centre.hpp"

#include <algorithm>
#include <limits>
#include <numeric>

namespace flightsim::solver {

namespace {
constexpr std::uint32_t leaf_size = 8;
}  // namespace

NearestCentre::NearestCentre(const Mesh& mesh, std::span<const CellIdx> cells) : cells_(cells.begin(), cells.end()) {
  if (cells_.empty()) return;
  // Sorted by the coordinate of the split axis level by level through an index permutation.
  std::vector<double> cx(cells_.size()), cy(cells_.size()), cz(cells_.size());
  for (std::size_t k = 0; k < cells_.size(); ++k)
    cx[k] = mesh.cells.cx[cells_[k]], cy[k] = mesh.cells.cy[cells_[k]], cz[k] = mesh.cells.cz[cells_[k]];
  x_ = std::move(cx), y_ = std::move(cy), z_ = std::move(cz);
  nodes_.reserve(2 * cells_.size() / leaf_size + 2);
  build(0, static_cast<std::uint32_t>(cells_.size()));
}

std::uint32_t NearestCentre::build(std::uint32_t begin, std::uint32_t end) {
  const auto id = static_cast<std::uint32_t>(nodes_.size());
  nodes_.push_back({begin, end, -1, 0.0, 0, 0});
  if (end - begin <= leaf_size) return id;
  double lo[3] = {x_[begin], y_[begin], z_[begin]}, hi[3] = {lo[0], lo[1], lo[2]};
  for (std::uint32_t k = begin; k < end; ++k) {
    const double p[3] = {x_[k], y_[k], z_[k]};
    for (int a = 0; a < 3; ++a) lo[a] = std::min(lo[a], p[a]), hi[a] = std::max(hi[a], p[a]);
  }
  int axis = 0;
  for (int a = 1; a < 3; ++a)
    if (hi[a] - lo[a] > hi[axis] - lo[axis]) axis = a;
  const std::vector<double>& coord = axis == 0 ? x_ : axis == 1 ? y_ : z_;
  // Median split of the entries [begin, end) by the axis: permute all four arrays together.
  std::vector<std::uint32_t> order(end - begin);
  std::iota(order.begin(), order.end(), begin);
  const std::uint32_t mid = (end - begin) / 2;
  std::nth_element(order.begin(), order.begin() + mid, order.end(),
                   [&](std::uint32_t a, std::uint32_t b) { return coord[a] < coord[b]; });
  const double split = coord[order[mid]];
  auto permute = [&](auto& v) {
    using T = typename std::decay_t<decltype(v)>::value_type;
    std::vector<T> tmp(order.size());
    for (std::size_t k = 0; k < order.size(); ++k) tmp[k] = v[order[k]];
    std::copy(tmp.begin(), tmp.end(), v.begin() + begin);
  };
  permute(cells_), permute(x_), permute(y_), permute(z_);
  // Left: entries [begin, begin + mid), all at or below split; right: the rest, at or above it.
  const std::uint32_t left = build(begin, begin + mid);
  const std::uint32_t right = build(begin + mid, end);
  nodes_[id].axis = axis, nodes_[id].split = split, nodes_[id].left = left, nodes_[id].right = right;
  return id;
}

void NearestCentre::search(std::uint32_t id, const Vec3& x, double& best, CellIdx& cell) const {
  const Node& n = nodes_[id];
  if (n.axis < 0) {
    for (std::uint32_t k = n.begin; k < n.end; ++k) {
      const double dx = x_[k] - x.x, dy = y_[k] - x.y, dz = z_[k] - x.z;
      const double d = dx * dx + dy * dy + dz * dz;
      if (d < best || (d == best && cells_[k] < cell)) best = d, cell = cells_[k];
    }
    return;
  }
  const double offset = (n.axis == 0 ? x.x : n.axis == 1 ? x.y : x.z) - n.split;
  const std::uint32_t near = offset <= 0.0 ? n.left : n.right, far = offset <= 0.0 ? n.right : n.left;
  search(near, x, best, cell);
  if (offset * offset <= best) search(far, x, best, cell);  // "<=": a tie may sit across the split
}

std::pair<double, CellIdx> NearestCentre::nearest(const Vec3& x) const {
  double best = std::numeric_limits<double>::infinity();
  CellIdx cell = 0;
  if (!nodes_.empty()) search(0, x, best, cell);
  return {best, cell};
}

}  // namespace flightsim::solver
