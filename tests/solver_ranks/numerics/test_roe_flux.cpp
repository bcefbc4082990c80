// SPDX-License-Identifier: MIT
#include "numerics/roe_flux.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>

namespace fs = flightsim::solver;

namespace {

constexpr fs::RoeParams prm{1.4, 0.1};

std::array<double, 5> as_array(const fs::Conserved& c) { return {c.rho, c.rho_u, c.rho_v, c.rho_w, c.rho_E}; }

flightsim::Vec3 unit(flightsim::Vec3 a) { return (1.0 / flightsim::norm(a)) * a; }

void expect_near(const fs::Conserved& a, const fs::Conserved& b, double tol) {
  const auto x = as_array(a), y = as_array(b);
  for (int k = 0; k < 5; ++k) EXPECT_NEAR(x[k], y[k], tol) << "component " << k;
}

}  // namespace

TEST(RoeFlux, EqualStatesGiveThePhysicalFluxOnAMovingSkewedFace) {
  const fs::Primitive q{1.3, 0.4, -0.2, 0.7, 0.9};
  const fs::FaceFrame face{unit({0.3, -0.8, 0.52}), 2.5, 0.37};
  const auto flux = fs::roe_flux(q, q, face, prm);
  const auto exact = 2.5 * fs::euler_flux(q, face.n, face.vn_grid, {1.4});
  expect_near(flux.f, exact, 1e-14);
}

TEST(RoeFlux, SwappingSidesAndNormalNegatesTheFlux) {
  const fs::Primitive l{1.0, 0.3, 0.1, -0.2, 1.0 / 1.4};
  const fs::Primitive r{0.4, -0.5, 0.6, 0.2, 0.25};
  const fs::FaceFrame f{unit({1.0, 2.0, -0.5}), 0.7, -0.15};
  const fs::FaceFrame back{-f.n, f.area, -f.vn_grid};  // the same face seen from the other side
  const auto a = fs::roe_flux(l, r, f, prm);
  const auto b = fs::roe_flux(r, l, back, prm);
  expect_near(a.f, -1.0 * b.f, 1e-14);
}

TEST(RoeFlux, StationaryContactAndShearAreExactOnASkewedMovingFace) {
  // Density and tangential velocity jump, same pressure and same normal velocity, and the face
  // moves with that normal velocity: the exact flux is pure pressure work, no mass crosses.
  const flightsim::Vec3 n = unit({0.6, -0.3, 0.74});
  const double vn = 0.23;
  const flightsim::Vec3 t = unit(flightsim::cross(n, {0.0, 0.0, 1.0}));
  const flightsim::Vec3 ul = vn * n + 0.4 * t, ur = vn * n - 0.9 * t;
  const fs::Primitive l{1.0, ul.x, ul.y, ul.z, 0.8};
  const fs::Primitive r{0.125, ur.x, ur.y, ur.z, 0.8};
  const auto flux = fs::roe_flux(l, r, {n, 1.7, vn}, prm);
  const fs::Conserved exact{0.0, 1.7 * 0.8 * n.x, 1.7 * 0.8 * n.y, 1.7 * 0.8 * n.z, 1.7 * 0.8 * vn};
  expect_near(flux.f, exact, 1e-14);
}

TEST(RoeFlux, UniformFlowThroughAFaceMovingWithItCarriesNoMass) {
  const fs::Primitive q{1.0, 0.3, -0.4, 0.5, 1.0 / 1.4};
  const flightsim::Vec3 n = unit({-0.2, 0.9, 0.4});
  const double vn = flightsim::dot(fs::velocity(q), n);
  const auto flux = fs::roe_flux(q, q, {n, 3.0, vn}, prm);
  EXPECT_NEAR(flux.f.rho, 0.0, 1e-15);
  EXPECT_NEAR(flux.f.rho_u, 3.0 * q.p * n.x, 1e-15);
  EXPECT_NEAR(flux.f.rho_E, 3.0 * q.p * vn, 1e-15);
}

TEST(RoeFlux, SupersonicRelativeFlowTakesTheUpwindFlux) {
  const flightsim::Vec3 n = unit({1.0, 1.0, 0.0});
  const fs::Primitive l{1.0, 1.2, 1.1, 0.1, 0.6};   // un ~ 1.63, c ~ 0.92
  const fs::Primitive r{0.5, 0.1, -0.3, 0.2, 0.2};
  const auto f = fs::roe_flux(l, r, {n, 1.0, -0.4}, prm);  // face moving against the flow
  expect_near(f.f, fs::euler_flux(l, n, -0.4, {1.4}), 1e-13);
  // The same face moving faster than the flow: relative flow is supersonic from the right.
  const fs::Primitive l2{0.5, 0.1, -0.3, 0.2, 0.2};
  const fs::Primitive r2{1.0, 0.2, 0.1, 0.1, 0.6};
  const auto g = fs::roe_flux(l2, r2, {n, 1.0, 2.5}, prm);
  expect_near(g.f, fs::euler_flux(r2, n, 2.5, {1.4}), 1e-13);
}

TEST(RoeFlux, EntropyFixKeepsTheSonicPointDissipative) {
  EXPECT_DOUBLE_EQ(fs::harten_abs(0.0, 0.1), 0.05);
  EXPECT_DOUBLE_EQ(fs::harten_abs(-0.3, 0.1), 0.3);
  EXPECT_NEAR(fs::harten_abs(0.1, 0.1), 0.1, 1e-16);  // continuous at |lambda| = delta
}

TEST(Eos, ConversionsRoundTrip) {
  const fs::Primitive q{0.8, 0.1, -0.7, 0.3, 0.5};
  const auto back = fs::to_primitive(fs::to_conserved(q, {1.4}), {1.4});
  EXPECT_NEAR(back.rho, q.rho, 1e-15);
  EXPECT_NEAR(back.v, q.v, 1e-15);
  EXPECT_NEAR(back.p, q.p, 1e-15);
  EXPECT_NEAR(fs::sound_speed({1.0, 0, 0, 0, 1.0 / 1.4}, {1.4}), 1.0, 1e-15);
}
