// SPDX-License-Identifier: MIT
// An acoustic pulse through a turning zone (issue 4): a pressure pulse above rotor zone A runs
// down through it while the zone turns (tip Mach 0.3); the pressure at a probe above the zone
// (where a reflection returns) and one below it (what is let through) against the same pulse
// on the conformal mesh of the same geometry and sizes, which has no interface, and on the same
// sliding mesh with its interfaces made walls (a blocked interface). Meshes at 0.6 of the
// other tests' sizes (about 30 s in all): at those sizes the meshes' own reflection hid it.
#include "mesh/gmsh_reader.hpp"
#include "support/test_meshes.hpp"
#include "time/flow_solver.hpp"
#include "two_zone_mesh.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

namespace fs = flightsim::solver;
namespace ft = flightsim::solver::testing;

namespace {

const flightsim::Vec3 centre{-1.3, 1.0, 0.0}, above{-1.3, 0.55, 0.0}, below{-1.3, -0.55, 0.0};

fs::Primitive pulse(double x, double y, double z) {
  const double r2 = (x - centre.x) * (x - centre.x) + (y - centre.y) * (y - centre.y) + (z - centre.z) * (z - centre.z);
  const double a = 0.01 * std::exp(-r2 / (0.35 * 0.35));
  return {1.0 + a, 0.0, 0.0, 0.0, (1.0 + 1.4 * a) / 1.4};  // isentropic: dp = c^2 drho
}

// p - p_inf at the probe: inverse-square-distance mean over the cells within 0.35 (the two
// meshes' cells differ; some are 0.3 across there).
double probe(const fs::FlowSolver& s, const flightsim::Vec3& at) {
  const fs::GridGeometry& g = s.geometry();
  double sum = 0.0, weight = 0.0;
  for (fs::CellIdx i = 0; i < s.mesh().n_owned; ++i) {
    const double dx = g.cx[i] - at.x, dy = g.cy[i] - at.y, dz = g.cz[i] - at.z, d2 = dx * dx + dy * dy + dz * dz;
    if (d2 > 0.35 * 0.35) continue;
    const double w = 1.0 / (d2 + 1e-4);
    sum += w * (s.primitive(i).p - 1.0 / 1.4), weight += w;
  }
  return sum / weight;
}

struct Signals {
  std::vector<double> above, below;
};

enum class Coupling { conservative, ghosts, walls, none };

// The pulse for 2.5 time units (c = 1) on a mesh; `walls` makes the interfaces slip walls (what
// a blocked interface would do), `none` is the conformal mesh.
constexpr double fine = 0.6;  // of the other tests' sizes: the pulse is 0.35 wide

// Each mesh is made once (Gmsh is not bit-reproducible here: the variants share one).
const fs::RawMesh& raw_mesh(bool conformal) {
  static const fs::RawMesh sliding = [] {
    ft::TempMesh file("acoustic_sliding");
    ft::write_two_zone_mesh(file.path(), fine);
    return fs::read_gmsh_file(file.path());
  }();
  static const fs::RawMesh one = [] {
    ft::TempMesh file("acoustic_conformal");
    ft::write_two_zone_conformal_mesh(file.path(), fine);
    return fs::read_gmsh_file(file.path());
  }();
  return conformal ? one : sliding;
}

Signals run(Coupling coupling, double omega) {
  fs::RawMesh raw = raw_mesh(coupling == Coupling::none);
  if (coupling == Coupling::walls)
    for (auto& g : raw.groups)
      if (g.name.rfind("interface", 0) == 0) g.name = "wall_" + g.name;
  const fs::Mesh mesh = fs::build_mesh(raw);
  fs::FlowSolver s(mesh, fs::SchemeParams{}, fs::DualTimeParams{.cfl = 2.5, .max_inner = 8, .tolerance = 1e-4},
                   fs::BoundaryData{{1.0, 0.0, 0.0, 0.0, 1.0 / 1.4}});
  if (coupling == Coupling::conservative || coupling == Coupling::ghosts)
    s.set_interfaces(ft::two_zone_axes(), coupling == Coupling::conservative);
  const double dt = 0.05;
  s.set_zone_poses(ft::two_zone_poses(mesh, 0.0, omega));
  s.set_state(pulse);
  Signals out;
  for (int n = 1; n <= 50; ++n) {
    (void)s.advance_zones(dt, ft::two_zone_poses(mesh, n * dt, omega));
    out.above.push_back(probe(s, above));
    out.below.push_back(probe(s, below));
  }
  return out;
}

double max_abs(const std::vector<double>& a, std::size_t from = 0) {
  double m = 0.0;
  for (std::size_t k = from; k < a.size(); ++k) m = std::max(m, std::abs(a[k]));
  return m;
}

// What comes back to the upper probe once the pulse has passed it (t >= 1.5), against the
// pulse's own peak there.
double reflection(const Signals& s) { return max_abs(s.above, 29) / max_abs(s.above); }

}  // namespace

TEST(SlidingInterfaceAcoustics, APulseCrossesATurningZoneWithLittleReflection) {
  const double omega = 0.3 / 0.9;  // tip Mach 0.3
  const Signals conservative = run(Coupling::conservative, omega);
  const Signals ghosts = run(Coupling::ghosts, omega);
  const Signals walls = run(Coupling::walls, 0.0);
  const Signals conformal = run(Coupling::none, 0.0);
  const double through = max_abs(conformal.below);
  std::printf("reflection (late signal above / its peak): conservative %.3f, eq. (4) ghosts %.3f, conformal mesh %.3f, "
              "interfaces as walls %.3f\n",
              reflection(conservative), reflection(ghosts), reflection(conformal), reflection(walls));
  std::printf("let through (peak below / conformal's): conservative %.3f, eq. (4) ghosts %.3f, walls %.3f\n",
              max_abs(conservative.below) / through, max_abs(ghosts.below) / through, max_abs(walls.below) / through);
  EXPECT_GT(through, 1e-4);  // the pulse reaches the lower probe
  // Bound: 10 % of the incident peak, what the conformal mesh itself gives at worst (measured
  // 2.4-5.4 % over runs: Gmsh's meshes differ run to run; the conformal mesh's own 2-10 %).
  for (const Signals* s : {&conservative, &ghosts}) {
    EXPECT_LT(reflection(*s), 0.10);
    EXPECT_NEAR(max_abs(s->below) / through, 1.0, 0.2);
  }
  // The check can see a blocked interface (measured 0.27-0.34, 6-10 times the interface's).
  EXPECT_GT(reflection(walls), 3.0 * reflection(conservative));
  EXPECT_GT(reflection(walls), 0.15);
}
