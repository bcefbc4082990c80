// SPDX-License-Identifier: MIT
#pragma once
// Cell fields, one contiguous array per component (STYLE §3.4), and the gather/scatter helpers
// that turn one cell's components into the kernels' small structs.
#include "mesh/mesh.hpp"
#include "numerics/eos.hpp"
#include "numerics/muscl.hpp"

#include <array>
#include <vector>

namespace flightsim::solver {

struct Field5 {
  std::array<std::vector<double>, 5> c;

  explicit Field5(std::size_t n = 0) {
    for (auto& v : c) v.assign(n, 0.0);
  }
  [[nodiscard]] std::size_t size() const noexcept { return c[0].size(); }
  void fill_zero() noexcept {
    for (auto& v : c)
      for (double& x : v) x = 0.0;
  }
};

// Conserved: rho, rho u, rho v, rho w, rho E.
inline Conserved gather_conserved(const Field5& q, CellIdx i) noexcept {
  return {q.c[0][i], q.c[1][i], q.c[2][i], q.c[3][i], q.c[4][i]};
}
inline void scatter(Field5& q, CellIdx i, const Conserved& v) noexcept {
  q.c[0][i] = v.rho, q.c[1][i] = v.rho_u, q.c[2][i] = v.rho_v, q.c[3][i] = v.rho_w, q.c[4][i] = v.rho_E;
}
inline void add(Field5& q, CellIdx i, const Conserved& v) noexcept {
  q.c[0][i] += v.rho, q.c[1][i] += v.rho_u, q.c[2][i] += v.rho_v, q.c[3][i] += v.rho_w, q.c[4][i] += v.rho_E;
}
inline void subtract(Field5& q, CellIdx i, const Conserved& v) noexcept {
  q.c[0][i] -= v.rho, q.c[1][i] -= v.rho_u, q.c[2][i] -= v.rho_v, q.c[3][i] -= v.rho_w, q.c[4][i] -= v.rho_E;
}

// Work fields gathered many times per face (primitives, gradients) are blocked per cell (AoS)
// rather than one array per component: a face then touches 2 cache lines per cell instead of
// 5 (primitives) or 15 (gradients). The state itself stays one array per conserved component.
struct PrimitiveField {
  std::vector<Primitive> q;
  explicit PrimitiveField(std::size_t n = 0) : q(n, Primitive{0, 0, 0, 0, 0}) {}
};
inline const Primitive& gather_primitive(const PrimitiveField& w, CellIdx i) noexcept { return w.q[i]; }
inline void scatter(PrimitiveField& w, CellIdx i, const Primitive& v) noexcept { w.q[i] = v; }

struct GradientField {
  std::vector<PrimitiveGradient> g;
  explicit GradientField(std::size_t n = 0) : g(n) {}
  void fill_zero() noexcept {
    for (auto& x : g) x = PrimitiveGradient{};
  }
};
inline const PrimitiveGradient& gather_gradient(const GradientField& g, CellIdx i) noexcept { return g.g[i]; }

// Apply f(component of a, component of b) to the five primitives in turn.
template <class A, class B, class F>
constexpr void for_each_primitive(A& a, B& b, F&& f) {
  f(a.rho, b.rho), f(a.u, b.u), f(a.v, b.v), f(a.w, b.w), f(a.p, b.p);
}

}  // namespace flightsim::solver
