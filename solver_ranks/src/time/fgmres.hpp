// SPDX-License-Identifier: MIT
#pragma once
// Flexible GMRES (Saad, SIAM J. Sci. Comput. 14, 1993), right-preconditioned, one cycle of at
// most m vectors from x = 0: x = Z y minimises |b - A x| over the span of Z, z_j = M_j^-1 v_j.
// Flexible because the preconditioner may change from vector to vector (matrix-free LU-SGS
// sweeps are not linear in their input: they take flux differences). Vectors are Field5 over
// the first n cells (a rank's owned cells); `dot` sums over every rank, so on a partition the
// iterates are the same on all of them. Modified Gram-Schmidt, Givens rotations. No allocation:
// the work is sized once (FgmresWork).
#include "mesh/fields.hpp"

#include <cmath>
#include <vector>

namespace flightsim::solver {

struct FgmresWork {
  std::vector<Field5> v, z;          // m + 1 Krylov vectors, m preconditioned ones
  std::vector<double> h, cs, sn, g;  // Hessenberg (column-major, m + 1 rows), rotations, rhs
  FgmresWork() = default;
  FgmresWork(int m, CellIdx n_cells)
      : v(m + 1, Field5(n_cells)), z(m, Field5(n_cells)), h((m + 1) * m), cs(m), sn(m), g(m + 1) {}
  [[nodiscard]] int max_vectors() const noexcept { return static_cast<int>(z.size()); }
};

namespace fgmres_detail {

inline void axpy(double a, const Field5& x, Field5& y, CellIdx n) {
  for (int c = 0; c < 5; ++c)
    for (CellIdx i = 0; i < n; ++i) y.c[c][i] += a * x.c[c][i];
}

inline void scale(double a, Field5& x, CellIdx n) {
  for (int c = 0; c < 5; ++c)
    for (CellIdx i = 0; i < n; ++i) x.c[c][i] *= a;
}

}  // namespace fgmres_detail

struct FgmresResult {
  int vectors = 0;           // Krylov vectors built (each one apply and one precondition)
  double residual_drop = 1;  // |b - A x| / |b|
};

// apply(z, out): out = A z. precondition(v, z): z ~ A^-1 v. dot(a, b): the global sum over
// the n cells' five components. Stops after m vectors or once |b - A x| <= rel_tol |b|.
template <class Apply, class Precondition, class Dot>
FgmresResult fgmres(const Field5& b, CellIdx n, double rel_tol, Apply&& apply, Precondition&& precondition,
                    Dot&& dot, FgmresWork& w, Field5& x) {
  using namespace fgmres_detail;
  const int m = w.max_vectors();
  const int rows = m + 1;
  auto H = [&](int i, int j) -> double& { return w.h[static_cast<std::size_t>(j) * rows + i]; };
  for (int c = 0; c < 5; ++c)
    for (CellIdx i = 0; i < n; ++i) x.c[c][i] = 0.0, w.v[0].c[c][i] = b.c[c][i];
  const double beta = std::sqrt(dot(b, b));
  FgmresResult result;
  if (!(beta > 0.0)) return result;
  scale(1.0 / beta, w.v[0], n);
  w.g.assign(rows, 0.0);
  w.g[0] = beta;
  int k = 0;
  for (; k < m; ++k) {
    precondition(w.v[k], w.z[k]);
    apply(w.z[k], w.v[k + 1]);
    for (int i = 0; i <= k; ++i) {  // modified Gram-Schmidt
      H(i, k) = dot(w.v[k + 1], w.v[i]);
      axpy(-H(i, k), w.v[i], w.v[k + 1], n);
    }
    const double h_next = std::sqrt(dot(w.v[k + 1], w.v[k + 1]));
    H(k + 1, k) = h_next;
    for (int i = 0; i < k; ++i) {  // earlier rotations on the new column
      const double a = H(i, k), bb = H(i + 1, k);
      H(i, k) = w.cs[i] * a + w.sn[i] * bb;
      H(i + 1, k) = -w.sn[i] * a + w.cs[i] * bb;
    }
    const double r = std::hypot(H(k, k), H(k + 1, k));
    w.cs[k] = H(k, k) / r, w.sn[k] = H(k + 1, k) / r;
    H(k, k) = r, H(k + 1, k) = 0.0;
    w.g[k + 1] = -w.sn[k] * w.g[k];
    w.g[k] = w.cs[k] * w.g[k];
    if (!(std::abs(w.g[k + 1]) > rel_tol * beta) || !(h_next > 0.0)) {  // converged, or the space is exhausted
      ++k;
      break;
    }
    scale(1.0 / h_next, w.v[k + 1], n);
  }
  // y from the triangle R y = g, then x = Z y.
  std::vector<double>& y = w.cs;  // the rotations are done with: reuse their storage
  for (int i = k - 1; i >= 0; --i) {
    double s = w.g[i];
    for (int j = i + 1; j < k; ++j) s -= H(i, j) * y[j];
    y[i] = s / H(i, i);
  }
  for (int j = 0; j < k; ++j) axpy(y[j], w.z[j], x, n);
  result.vectors = k;
  result.residual_drop = std::abs(w.g[k]) / beta;
  return result;
}

}  // namespace flightsim::solver
