// SPDX-License-Identifier: MIT
#include "numerics/limiters.hpp"
#include "numerics/muscl.hpp"

#include <gtest/gtest.h>

namespace fs = flightsim::solver;

TEST(Limiter, SmoothPsiIsBoundedByOneAndByTheRatioAndIsC1) {
  for (double y = 0.0; y < 5.0; y += 0.01) {
    const double psi = fs::smooth_limiter_psi(y);
    EXPECT_GE(psi, 0.0);
    EXPECT_LE(psi, 1.0 + 1e-15);
    EXPECT_LE(psi, y + 1e-15);  // face value stays within the neighbours' range
  }
  const double h = 1e-7;  // continuous slope at the switch y = 3/2
  EXPECT_NEAR((fs::smooth_limiter_psi(1.5) - fs::smooth_limiter_psi(1.5 - h)) / h, 0.0, 1e-6);
  EXPECT_DOUBLE_EQ(fs::smooth_limiter_psi(1.5), 1.0);
}

TEST(Limiter, FaceRatioLimitsOvershootsOnly) {
  EXPECT_DOUBLE_EQ(fs::face_limiter(0.1, 1.0, -1.0), 1.0);  // well inside the bounds
  const double psi = fs::face_limiter(0.4, 0.2, -1.0);      // would overshoot the max by 2x
  EXPECT_LE(0.4 * psi, 0.2);
  EXPECT_EQ(fs::face_limiter(-0.3, 0.5, 0.0), 0.0);  // a local minimum: first order
  EXPECT_EQ(fs::face_limiter(0.0, 0.0, 0.0), 1.0);
}

TEST(Muscl, LinearFieldIsReconstructedExactlyAtASkewedFace) {
  const fs::PrimitiveGradient g{{0.3, -0.2, 0.5}, {0.1, 0, 0}, {0, 0.2, 0}, {0, 0, -0.1}, {0.05, 0.05, 0.05}};
  const fs::Primitive qi{1.0, 0.2, 0.1, 0.0, 0.7};
  const flightsim::Vec3 dx{0.45, 0.3, -0.05};
  const auto q = fs::muscl_face_state(qi, g, dx);
  EXPECT_NEAR(q.rho, 1.0 + flightsim::dot(g.rho, dx), 1e-15);
  EXPECT_NEAR(q.p, 0.7 + flightsim::dot(g.p, dx), 1e-15);
  EXPECT_NEAR(fs::centred_share({0.5, 0.2, 0.0}, {1.0, 0.0, 0.0}), 0.5, 1e-15);
}

// The cell's factor from its extreme increments equals the minimum of the face factors.
TEST(Limiter, CellFactorFromExtremeIncrementsIsTheMinimumOverFaces) {
  std::uint64_t seed = 7;
  const auto uniform = [&seed](double lo, double hi) {
    seed = seed * 6364136223846793005ull + 1442695040888963407ull;
    return lo + (hi - lo) * static_cast<double>(seed >> 11) / 9007199254740992.0;
  };
  double worst = 0.0;
  for (int trial = 0; trial < 20000; ++trial) {
    const double dmax = trial % 7 == 0 ? 0.0 : uniform(0.0, 1.0), dmin = trial % 11 == 0 ? 0.0 : uniform(-1.0, 0.0);
    double by_face = 1.0, d_pos = 0.0, d_neg = 0.0;
    for (int f = 0; f < 4 + trial % 3; ++f) {
      const double d = uniform(-1.5, 1.5);
      by_face = std::min(by_face, fs::face_limiter(d, dmax, dmin));
      d_pos = std::max(d_pos, d), d_neg = std::min(d_neg, d);
    }
    worst = std::max(worst, std::abs(fs::cell_limiter(d_pos, d_neg, dmax, dmin) - by_face));
  }
  EXPECT_LE(worst, 4e-16);  // psi rounded at another y at most
}
