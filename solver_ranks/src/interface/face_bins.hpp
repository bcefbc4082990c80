// SPDX-License-Identifier: MIT
#pragma once
// Uniform bins over a rectangle of a parameter plane, optionally periodic in u (the azimuth of
// a cylinder): which faces may touch a given box. Built once per side; a query visits the bins
// the box covers and allocates nothing. A face listed in several bins is visited once per bin:
// the caller removes repeats.
#include <cstdint>
#include <span>
#include <vector>

namespace flightsim::solver {

struct Box2 {
  double u0 = 0.0, v0 = 0.0, u1 = 0.0, v1 = 0.0;  // u0 <= u1, v0 <= v1
};

constexpr bool overlaps(const Box2& a, const Box2& b) noexcept {
  return a.u0 <= b.u1 && b.u0 <= a.u1 && a.v0 <= b.v1 && b.v0 <= a.v1;
}

class FaceBins {
 public:
  FaceBins() = default;
  // Bins the faces `faces` (indices into `boxes`) over `extent` with cells of about `cell`
  // on a side. period > 0: u is periodic with that period (extent.u0 .. u0 + period).
  FaceBins(std::span<const Box2> boxes, std::span<const std::uint32_t> faces, Box2 extent, double cell,
           double period);

  template <class Visit>
  void visit(const Box2& box, Visit&& visit_face) const {
    if (faces_.empty()) return;
    const Range u = u_range(box.u0, box.u1);
    const Range v = v_range(box.v0, box.v1);
    for (std::int64_t j = v.first; j <= v.last; ++j) {
      for (std::int64_t i = u.first; i <= u.last; ++i) {
        const std::size_t cell = static_cast<std::size_t>(j) * nu_ + wrap_u(i);
        for (std::uint32_t k = start_[cell]; k < start_[cell + 1]; ++k) visit_face(faces_[k]);
      }
    }
  }

 private:
  struct Range {
    std::int64_t first = 0, last = -1;  // empty when last < first
  };
  [[nodiscard]] Range u_range(double lo, double hi) const noexcept;
  [[nodiscard]] Range v_range(double lo, double hi) const noexcept;
  [[nodiscard]] std::size_t wrap_u(std::int64_t i) const noexcept;

  Box2 extent_{};
  double du_ = 1.0, dv_ = 1.0;
  std::size_t nu_ = 0, nv_ = 0;
  bool periodic_ = false;
  std::vector<std::uint32_t> start_;  // nu * nv + 1, CSR into faces_; cell (i, j) at j * nu + i
  std::vector<std::uint32_t> faces_;
};

}  // namespace flightsim::solver
