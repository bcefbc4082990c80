// SPDX-License-Identifier: MIT
#include "interface/face_bins.hpp"

#include <algorithm>
#include <cmath>

namespace flightsim::solver {

namespace {

// Index of the cell holding x; clamped in double first so that a wild coordinate cannot
// overflow the integer conversion.
std::int64_t cell_of(double x, double origin, double width) noexcept {
  const double c = std::floor((x - origin) / width);
  return static_cast<std::int64_t>(std::clamp(c, -1e15, 1e15));
}

}  // namespace

FaceBins::FaceBins(std::span<const Box2> boxes, std::span<const std::uint32_t> faces, Box2 extent, double cell,
                   double period)
    : extent_(extent), periodic_(period > 0.0) {
  if (faces.empty()) return;
  const double width_u = periodic_ ? period : extent.u1 - extent.u0;
  const double width_v = extent.v1 - extent.v0;
  // Never more than a few cells per face: a tiny `cell` must not blow up the memory.
  const double min_cell = std::sqrt(width_u * width_v / (4.0 * static_cast<double>(faces.size())));
  cell = std::max(cell, min_cell);
  auto count = [](double width, double c) {
    return static_cast<std::size_t>(std::max(1.0, std::floor(width / c)));
  };
  nu_ = count(width_u, cell);
  nv_ = count(width_v, cell);
  du_ = width_u / static_cast<double>(nu_);
  dv_ = width_v / static_cast<double>(nv_);

  // Two passes over the faces: count per cell, then fill (CSR).
  std::vector<std::uint32_t> count_per_cell(nu_ * nv_ + 1, 0);
  auto for_cells = [&](const Box2& b, auto&& f) {
    const Range u = u_range(b.u0, b.u1);
    const Range v = v_range(b.v0, b.v1);
    for (std::int64_t j = v.first; j <= v.last; ++j)
      for (std::int64_t i = u.first; i <= u.last; ++i) f(static_cast<std::size_t>(j) * nu_ + wrap_u(i));
  };
  for (const std::uint32_t f : faces) for_cells(boxes[f], [&](std::size_t c) { ++count_per_cell[c + 1]; });
  start_.assign(nu_ * nv_ + 1, 0);
  for (std::size_t c = 0; c < nu_ * nv_; ++c) start_[c + 1] = start_[c] + count_per_cell[c + 1];
  faces_.resize(start_.back());
  std::vector<std::uint32_t> fill(start_.begin(), start_.end() - 1);
  for (const std::uint32_t f : faces) for_cells(boxes[f], [&](std::size_t c) { faces_[fill[c]++] = f; });
}

FaceBins::Range FaceBins::u_range(double lo, double hi) const noexcept {
  Range r{cell_of(lo, extent_.u0, du_), cell_of(hi, extent_.u0, du_)};
  if (periodic_) {
    // A box as wide as the period covers every cell once.
    if (r.last - r.first + 1 >= static_cast<std::int64_t>(nu_)) r = {0, static_cast<std::int64_t>(nu_) - 1};
    return r;
  }
  r.first = std::max<std::int64_t>(r.first, 0);
  r.last = std::min<std::int64_t>(r.last, static_cast<std::int64_t>(nu_) - 1);
  return r;
}

FaceBins::Range FaceBins::v_range(double lo, double hi) const noexcept {
  Range r{cell_of(lo, extent_.v0, dv_), cell_of(hi, extent_.v0, dv_)};
  r.first = std::max<std::int64_t>(r.first, 0);
  r.last = std::min<std::int64_t>(r.last, static_cast<std::int64_t>(nv_) - 1);
  return r;
}

std::size_t FaceBins::wrap_u(std::int64_t i) const noexcept {
  const auto n = static_cast<std::int64_t>(nu_);
  return static_cast<std::size_t>(((i % n) + n) % n);
}

}  // namespace flightsim::solver
