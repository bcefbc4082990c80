// SPDX-License-Identifier: MIT
#include "numerics/boundary_states.hpp"
#include "numerics/roe_flux.hpp"

#include <gtest/gtest.h>

namespace fs = flightsim::solver;

namespace {
flightsim::Vec3 unit(flightsim::Vec3 a) { return (1.0 / flightsim::norm(a)) * a; }
}  // namespace

TEST(SlipWall, MovingWallFluxCarriesNoMassAndOnlyPressureForces) {
  const fs::Primitive in{1.1, 0.3, -0.2, 0.45, 0.8};
  const fs::FaceFrame face{unit({0.2, 0.5, -0.9}), 1.3, -0.35};
  const auto ghost = fs::slip_wall_ghost(in, face);
  const auto flux = fs::roe_flux(in, ghost, face, {1.4, 0.1});
  EXPECT_NEAR(flux.f.rho, 0.0, 1e-15);
  // Momentum flux is normal to the wall (no shear from a slip wall).
  const flightsim::Vec3 m{flux.f.rho_u, flux.f.rho_v, flux.f.rho_w};
  const flightsim::Vec3 tangential = m - flightsim::dot(m, face.n) * face.n;
  EXPECT_NEAR(flightsim::norm(tangential), 0.0, 1e-15);
  // Energy flux is the wall pressure's work p_w vn A.
  EXPECT_NEAR(flux.f.rho_E, flightsim::dot(m, face.n) * face.vn_grid, 1e-15);
}

TEST(SlipWall, FlowAlreadyTangentToTheMovingWallIsUnchanged) {
  const fs::FaceFrame face{unit({0.0, 1.0, 1.0}), 1.0, 0.2};
  const flightsim::Vec3 u = 0.2 * face.n + flightsim::Vec3{0.5, 0.0, 0.0};
  const fs::Primitive in{1.0, u.x, u.y, u.z, 0.7};
  const auto g = fs::slip_wall_ghost(in, face);
  EXPECT_NEAR(g.u, in.u, 1e-16);
  EXPECT_NEAR(g.v, in.v, 1e-16);
  EXPECT_NEAR(g.w, in.w, 1e-16);
}

TEST(FarField, FreestreamInsideReturnsTheFreestreamBitForBitOnAMovingFace) {
  const fs::Primitive inf{1.0, 0.3, 0.05, -0.1, 1.0 / 1.4};
  for (const flightsim::Vec3 dir : {flightsim::Vec3{1, 0, 0}, flightsim::Vec3{-1, 0.2, 0}, flightsim::Vec3{0.1, -0.3, 1}}) {
    const fs::FaceFrame face{unit(dir), 1.0, 0.17};
    const auto g = fs::farfield_ghost(inf, inf, face, {1.4});
    EXPECT_EQ(g.rho, inf.rho);
    EXPECT_EQ(g.u, inf.u);
    EXPECT_EQ(g.v, inf.v);
    EXPECT_EQ(g.w, inf.w);
    EXPECT_EQ(g.p, inf.p);
  }
}

TEST(FarField, SubsonicOutflowKeepsTheOutgoingInvariantAndInsideEntropy) {
  const fs::Primitive inf{1.0, 0.3, 0.0, 0.0, 1.0 / 1.4};
  const fs::Primitive in{1.05, 0.35, 0.02, 0.0, 0.75};
  const fs::FaceFrame face{{1.0, 0.0, 0.0}, 1.0, 0.0};
  const fs::GasParams gas{1.4};
  const auto g = fs::farfield_ghost(in, inf, face, gas);
  const double rp_in = in.u + 2.0 * fs::sound_speed(in, gas) / 0.4;
  const double rm_inf = inf.u - 2.0 * fs::sound_speed(inf, gas) / 0.4;
  EXPECT_NEAR(g.u + 2.0 * fs::sound_speed(g, gas) / 0.4, rp_in, 1e-13);
  EXPECT_NEAR(g.u - 2.0 * fs::sound_speed(g, gas) / 0.4, rm_inf, 1e-13);
  EXPECT_NEAR(g.p / std::pow(g.rho, 1.4), in.p / std::pow(in.rho, 1.4), 1e-13);
  EXPECT_NEAR(g.v, in.v, 1e-15);
}

TEST(FarField, SupersonicInflowIsTheFreestream) {
  const fs::Primitive inf{1.0, 2.0, 0.0, 0.0, 1.0 / 1.4};
  const fs::Primitive in{0.7, 0.1, 0.3, 0.0, 0.5};
  const auto g = fs::farfield_ghost(in, inf, {{-1.0, 0.0, 0.0}, 1.0, 0.0}, {1.4});
  EXPECT_EQ(g.rho, inf.rho);
  EXPECT_EQ(g.u, inf.u);
}

TEST(SlipWall, PistonPressureIsTheAcousticImpedanceTimesTheWallSpeed) {
  // A wall moving into gas at rest with speed U (along n, out of the gas) raises the pressure by
  // rho c U to first order (linear acoustics); the Roe wall flux must reproduce that.
  const fs::Primitive rest{1.0, 0.0, 0.0, 0.0, 1.0 / 1.4};
  for (const double u : {1e-3, -1e-3}) {
    const fs::FaceFrame face{{0.0, 0.0, 1.0}, 1.0, -u};  // vn_grid = -U: moving into the gas
    const auto flux = fs::roe_flux(rest, fs::slip_wall_ghost(rest, face), face, {1.4, 0.1});
    EXPECT_NEAR(flux.f.rho_w, rest.p + 1.0 * 1.0 * u, 2.0 * u * u);
  }
}
