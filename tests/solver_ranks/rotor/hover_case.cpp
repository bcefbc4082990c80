// SPDX-License-Identifier: MIT
#include "rotor/hover_case.hpp"

#include "mesh/mesh_builder.hpp"
#include "rotor/polar_file.hpp"
#include "support/stretched_box.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numbers>

namespace flightsim::solver::testing {

Mesh hover_mesh(const HoverCase& c) {
  const int n = c.cells_per_radius;
  const double h = 1.0 / n;
  const double w = h * std::ceil(c.core_half_width * n);
  const auto xz = stretched_coordinates(-8.0, -w, w, 8.0, h, 1.2);
  // Whole cells from -(below n + 1/2) h to (above n + 1/2) h: cell centres on y = 0.
  const double below = std::round(c.core_below * n) + 0.5, above = std::floor(c.core_above * n) + 0.5;
  const auto y = stretched_coordinates(-14.0, -below * h, above * h, 8.0, h, 1.2);
  return build_mesh(hex_grid(xz, y, xz));
}

const AirfoilPolar& naca0012() {
  static const AirfoilPolar polar = read_polar_csv(FLIGHTSIM_SOURCE_DIR "/configs/airfoils/naca0012.csv");
  return polar;
}

HoverResult run_hover(const HoverCase& c) {
  const Mesh mesh = hover_mesh(c);
  const GasParams gas{};
  const Primitive still{1.0, 0.0, c.descent, 0.0, 1.0 / gas.gamma};  // the rotor descends: air comes up
  FlowSolver solver(mesh, SchemeParams{.reconstruction = c.reconstruction, .limiter = c.limiter, .gradients = c.gradients},
                    DualTimeParams{.inner = c.inner_scheme, .cfl = c.cfl, .max_inner = c.inner, .tolerance = 1e-30},
                    BoundaryData{still});
  solver.set_pose(RigidPose{});
  solver.set_state([&](double, double, double) { return still; });
  DiskRotor rotor{.name = "test", .hub = {}, .axis = {0, 1, 0}, .spin = 1, .radius = 1.0, .root_cutout = 0.15,
                  .root_chord = 0.15, .tip_chord = 0.15, .twist = c.twist_deg * std::numbers::pi / 180.0, .blades = 4,
                  .polar = &naca0012()};
  ActuatorDisk disk(rotor, DiskDiscretisation{.radial = c.radial_stations, .azimuthal = c.azimuthal_stations,
                                       .thickness = static_cast<double>(c.disk_layers) / c.cells_per_radius, .tip_loss = c.tip_loss},
                    mesh, nullptr);
  const DiskCommand cmd{.omega = c.tip_mach, .collective = c.collective_deg * std::numbers::pi / 180.0};
  std::vector<CellSource> sources;
  HoverResult res;
  res.cells = mesh.n_owned;
  for (int k = 0; k < c.calls; ++k) {
    sources.clear();
    res.load = disk.evaluate(cmd, solver.conserved(), gas, BodyMotion{}, sources);
    res.thrust_history.push_back(res.load.thrust);
    res.inflow_history.push_back(res.load.mean_inflow);
    solver.set_sources(sources);
    (void)solver.advance(c.dt, RigidPose{});
  }
  sources.clear();
  res.load = disk.evaluate(cmd, solver.conserved(), gas, BodyMotion{}, sources);
  res.v_h = std::sqrt(res.load.thrust / (2.0 * std::numbers::pi));
  // Downward speed on the axis 2 R below the disk: mean over cells within 0.2 R of (0, -2, 0).
  double sum = 0.0, vol = 0.0;
  for (CellIdx i = 0; i < mesh.n_owned; ++i) {
    const double dx = mesh.cells.cx[i], dy = mesh.cells.cy[i] + 2.0, dz = mesh.cells.cz[i];
    if (dx * dx + dy * dy + dz * dz > 0.04) continue;
    const Primitive w = solver.primitive(i);
    sum -= mesh.cells.volume[i] * (w.v - c.descent), vol += mesh.cells.volume[i];
  }
  res.wake_speed = sum / vol;
  // Ring means (width R / 6) on the planes 1 and 2 R below the disk.
  for (const double yp : {-1.0, -2.0})
    for (double rb = 0.0; rb < 1.5; rb += 1.0 / 6.0) {
      double s2 = 0.0, v2 = 0.0;
      for (CellIdx i = 0; i < mesh.n_owned; ++i) {
        const double r = std::hypot(mesh.cells.cx[i], mesh.cells.cz[i]);
        if (std::abs(mesh.cells.cy[i] - yp) > 0.09 || r < rb || r >= rb + 1.0 / 6.0) continue;
        s2 -= mesh.cells.volume[i] * (solver.primitive(i).v - c.descent), v2 += mesh.cells.volume[i];
      }
      if (v2 > 0.0) res.wake_peak = std::max(res.wake_peak, s2 / v2);
    }
  if (std::getenv("FLIGHTSIM_HOVER_PROFILES")) {
    for (const double yp : {0.0, -0.5, -1.0, -2.0, -4.0, -8.0}) {
      std::printf("y = %5.1f:", yp);
      for (double rb = 0.0; rb < 1.6; rb += 0.1666) {
        double s2 = 0.0, v2 = 0.0;
        for (CellIdx i = 0; i < mesh.n_owned; ++i) {
          const double r = std::hypot(mesh.cells.cx[i], mesh.cells.cz[i]);
          if (std::abs(mesh.cells.cy[i] - yp) > 0.09 || r < rb || r >= rb + 0.1666) continue;
          s2 -= mesh.cells.volume[i] * solver.primitive(i).v, v2 += mesh.cells.volume[i];
        }
        std::printf(" %6.4f", v2 > 0 ? s2 / v2 : 0.0);
      }
      std::printf("\n");
    }
  }
  return res;
}

}  // namespace flightsim::solver::testing
