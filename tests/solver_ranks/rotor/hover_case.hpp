// SPDX-License-Identifier: MIT
#pragma once
// A captive rotor on a blade-element actuator disk in a box of stretched hexahedra, iterated
// to a steady state (dual time with a very large step). Solver units with L = R: radius 1,
// tip speed omega R in units of c_inf. The disk lies in the plane y = 0 of cell centres.
#include "mesh/mesh.hpp"
#include "rotor/actuator_disk.hpp"
#include "time/flow_solver.hpp"

#include <vector>

namespace flightsim::solver::testing {

struct HoverCase {
  double tip_mach = 0.6;
  double collective_deg = 14.0;
  double descent = 0.0;        // axial descent speed: the air comes up through the disk (solver units)
  int calls = 100;             // evaluations of the disk, each followed by `inner` iterations
  int inner = 10;
  double dt = 1e6;             // physical step: huge for a steady state
  bool tip_loss = false;
  double twist_deg = -40.0;    // near the ideal twist: the inflow nearly uniform, as momentum theory assumes
  int cells_per_radius = 6;    // core spacing R / n; the disk plane is a plane of cell centres
  int disk_layers = 3;         // cell layers the disk's force is spread over (thickness layers R / n)
  int radial_stations = 5, azimuthal_stations = 24;
  Reconstruction reconstruction = Reconstruction::limited;
  GradientScheme gradients = GradientScheme::least_squares;
  LimiterParams limiter{};
  InnerScheme inner_scheme = InnerScheme::rk2;
  double cfl = 2.5;            // pseudo-time CFL of the inner iterations (LU-SGS: DualTimeParams' default)
  // Cells in the core box (|x|, |z| <= core_half_width R, from core_below R under the disk to
  // core_above R over it) are R / cells_per_radius; stretched outside.
  double core_half_width = 1.25, core_below = 3.0, core_above = 0.5;
};

struct HoverResult {
  RotorLoad load;
  double v_h = 0.0;            // momentum theory sqrt(T / (2 rho A)) with the computed T
  double wake_speed = 0.0;     // downward speed on the axis, 2 R below the disk
  double wake_peak = 0.0;      // largest ring-mean downward speed 1 to 2 R below the disk
  std::vector<double> thrust_history;
  std::vector<double> inflow_history;  // the disk's area-mean inflow u_p through it, each call
  std::size_t cells = 0;
};

Mesh hover_mesh(const HoverCase& c);
const AirfoilPolar& naca0012();  // configs/airfoils/naca0012.csv
HoverResult run_hover(const HoverCase& c);

}  // namespace flightsim::solver::testing
