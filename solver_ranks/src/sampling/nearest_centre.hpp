// SPDX-License-Identifier: MIT
#pragma once
// Nearest cell centre to a point among a set of cells: a k-d tree over their centres (median
// splits on the widest axis, leaves of a few cells). Built once for a grid that does not move
// in the frame the queries are in; a query costs O(log n) where a search in growing shells of
// buckets cost thousands of empty buckets wherever the cells are much larger than the buckets
// (the viewer's lattice over the far field: 2 s of a flight's start).
#include "geometry/vec3.hpp"
#include "mesh/mesh.hpp"

#include <cstdint>
#include <span>
#include <utility>
#include <vector>

namespace flightsim::solver {

class NearestCentre {
 public:
  // Over `cells` of `mesh` (their centres as they are now).
  NearestCentre(const Mesh& mesh, std::span<const CellIdx> cells);

  // The squared distance to the nearest centre and its cell (ties to the lower cell index);
  // (infinity, 0) with no cells.
  [[nodiscard]] std::pair<double, CellIdx> nearest(const Vec3& x) const;

 private:
  struct Node {
    std::uint32_t begin, end;  // cells_[begin, end) below this node
    std::int32_t axis;         // split axis (0, 1, 2), or -1 for a leaf
    double split;              // the split coordinate: the left child's cells are at or below it
    std::uint32_t left, right;
  };
  std::vector<CellIdx> cells_;
  std::vector<double> x_, y_, z_;  // per entry of cells_
  std::vector<Node> nodes_;
  std::uint32_t build(std::uint32_t begin, std::uint32_t end);
  void search(std::uint32_t node, const Vec3& x, double& best, CellIdx& cell) const;
};

}  // namespace flightsim::solver
