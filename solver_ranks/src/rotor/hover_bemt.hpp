// SPDX-License-Identifier: MIT
#pragma once
// Blade-element momentum theory for a rotor in hover (the reference the resolved rotor's
// thrust is held against, issue 4): in each annulus the blade elements' thrust equals the
// momentum flux through it, B dT_section = 4 pi rho r F v^2 dr, solved for the induced
// velocity v by bisection (F: Prandtl's tip loss, or 1). A kernel: numbers in, numbers out.
#include "rotor/blade_element.hpp"

#include <vector>

namespace flightsim::solver {

struct HoverRotor {
  int blades = 2;
  double radius = 1.0, root_cutout = 0.0;   // cutout as a fraction of the radius
  double root_chord = 0.1, tip_chord = 0.1; // linear between the cutout and the tip
  double collective = 0.0, twist = 0.0;     // pitch at 0.75 R; linear twist from cutout to tip
  const AirfoilPolar* polar = nullptr;
};

struct HoverBemt {
  double thrust = 0.0, torque = 0.0;  // whole rotor, the units of rho, omega and the radius
  std::vector<double> r, inflow;      // station radii and induced velocities
};

// rho, omega (rad per time unit, > 0), `stations` annuli of equal width.
[[nodiscard]] inline HoverBemt hover_bemt(const HoverRotor& rt, double rho, double omega, int stations = 40,
                                          bool tip_loss = true) {
  HoverBemt out;
  const double R = rt.radius, r0 = rt.root_cutout * R, dr = (R - r0) / stations;
  for (int k = 0; k < stations; ++k) {
    const double r = r0 + (k + 0.5) * dr, x = r / R;
    const double chord = rt.root_chord + (rt.tip_chord - rt.root_chord) * (x - rt.root_cutout) / (1.0 - rt.root_cutout);
    const double theta = rt.collective + rt.twist * (x - 0.75) / (1.0 - rt.root_cutout);
    auto excess = [&](double v) {  // blade elements' thrust minus the momentum flux, per dr
      const SectionLoad s = section_load(rho, omega * r, v, theta, chord, *rt.polar);
      const double F = tip_loss ? prandtl_tip_loss(rt.blades, x, s.phi) : 1.0;
      return rt.blades * s.axial - 4.0 * 3.14159265358979323846 * rho * r * F * v * v;
    };
    double lo = 0.0, hi = omega * r;  // the excess falls from >= 0 at v = 0 to < 0 well before
    if (excess(lo) <= 0.0) hi = 0.0;  // no lift at zero inflow: none induced
    for (int it = 0; it < 100 && hi - lo > 1e-14 * omega * R; ++it) {
      const double mid = 0.5 * (lo + hi);
      (excess(mid) > 0.0 ? lo : hi) = mid;
    }
    const double v = 0.5 * (lo + hi);
    const SectionLoad s = section_load(rho, omega * r, v, theta, chord, *rt.polar);
    out.thrust += rt.blades * s.axial * dr;
    out.torque -= rt.blades * s.tangential * r * dr;
    out.r.push_back(r), out.inflow.push_back(v);
  }
  return out;
}

}  // namespace flightsim::solver
