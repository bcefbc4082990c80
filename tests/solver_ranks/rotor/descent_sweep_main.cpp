// SPDX-License-Identifier: MIT
// descent_sweep: the captive actuator disk of hover_case.hpp in steady axial descent at the
// given ratios V_d / v_h (v_h from a hover run first), time-accurate; prints one JSON line per
// ratio: mean thrust and its rms fluctuation over the hover's, the mean induced velocity through
// the disk over v_h of the run's own thrust, and what Castles & Gray measured at the same
// effective descent ratio (rotor/induced_velocity_fit.hpp: Leishman's fit as published, and
// over its hover value, as a momentum inflow). For measuring the
// vortex-ring state by hand (issue 23); the tests fly CI-sized versions.
#include "rotor/descent_case.hpp"
#include "rotor/induced_velocity_fit.hpp"

#include <CLI/CLI.hpp>

#include <chrono>
#include <cstdio>

namespace ft = flightsim::solver::testing;
namespace fs = flightsim::solver;

int main(int argc, char** argv) {
  CLI::App app{"Actuator disk in axial descent: thrust, its fluctuation and the induced velocity as JSON"};
  std::vector<double> ratios{0.0, 0.7};
  ft::HoverCase c;
  ft::DescentStatistics stats;
  std::string reconstruction = "limited", gradients = "least_squares", limiter = "barth_jespersen", inner = "rk2";
  int hover_calls = 150;
  app.add_option("--ratios", ratios, "descent speeds over the hover's v_h")->delimiter(',');
  app.add_option("--cells-per-radius", c.cells_per_radius, "core spacing R / n");
  app.add_option("--core-half-width", c.core_half_width, "core box half width (R)");
  app.add_option("--core-below", c.core_below, "core box depth under the disk (R)");
  app.add_option("--core-above", c.core_above, "core box height over the disk (R)");
  app.add_option("--disk-layers", c.disk_layers, "cell layers the disk's force is spread over");
  app.add_option("--dt", stats.dt, "physical step (L / c_inf; R = L)");
  app.add_option("--steps", stats.steps, "physical steps per descent");
  app.add_option("--from", stats.from, "steps left out of the statistics (start-up)");
  app.add_option("--inner", stats.inner, "inner iterations per step");
  app.add_option("--hover-calls", hover_calls, "steady hover iterations for v_h");
  app.add_option("--cfl", c.cfl, "pseudo-time CFL (rk2 2.5, lusgs 1000)");
  app.add_option("--inner-solver", inner)->check(CLI::IsMember({"rk2", "lusgs"}));
  app.add_option("--reconstruction", reconstruction)->check(CLI::IsMember({"first_order", "limited", "unlimited"}));
  app.add_option("--gradients", gradients)->check(CLI::IsMember({"least_squares", "least_squares_nodes"}));
  app.add_option("--limiter", limiter)->check(CLI::IsMember({"barth_jespersen", "venkatakrishnan"}));
  app.add_option("--k", c.limiter.k, "Venkatakrishnan's K (R = 1)");
  CLI11_PARSE(app, argc, argv);
  c.reconstruction = reconstruction == "first_order" ? fs::Reconstruction::first_order
                     : reconstruction == "unlimited" ? fs::Reconstruction::unlimited
                                                     : fs::Reconstruction::limited;
  c.gradients = gradients == "least_squares" ? fs::GradientScheme::least_squares : fs::GradientScheme::least_squares_nodes;
  c.limiter.kind = limiter == "venkatakrishnan" ? fs::LimiterKind::venkatakrishnan : fs::LimiterKind::barth_jespersen;
  c.inner_scheme = inner == "rk2" ? fs::InnerScheme::rk2 : fs::InnerScheme::lusgs;
  if (c.inner_scheme == fs::InnerScheme::lusgs && app.count("--cfl") == 0) c.cfl = fs::DualTimeParams::lusgs_default_cfl;
  try {
    ft::HoverCase hover_case = c;
    hover_case.calls = hover_calls;
    const auto t0 = std::chrono::steady_clock::now();
    const ft::HoverResult hover = ft::run_hover(hover_case);
    std::printf("{\"ratio\": \"hover (steady)\", \"cells\": %zu, \"thrust\": %.6f, \"v_h\": %.6f, \"wall_s\": %.1f}\n",
                hover.cells, hover.load.thrust, hover.v_h,
                std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    std::fflush(stdout);
    for (const double ratio : ratios) {
      const auto t1 = std::chrono::steady_clock::now();
      const ft::DescentRow r = ft::descend(ratio, hover.v_h, c, stats);
      const ft::DescentAgainstMeasurement m = ft::against_measurement(r, hover.v_h);
      const double x = m.effective_ratio;
      std::printf("{\"ratio\": %.3f, \"thrust_over_hover\": %.4f, \"rms_over_thrust\": %.4f, \"rms_over_hover\": %.5f, "
                  "\"effective_ratio\": %.3f, \"induced_over_v_h\": %.4f, \"measured_shape\": %.4f, \"leishman_fit\": %.4f, "
                  "\"induced_rms_over_v_h\": %.4f, \"wall_s\": %.1f}\n",
                  ratio, r.mean / hover.load.thrust, m.rms_over_thrust, r.rms / hover.load.thrust, x, m.induced_over_v_h,
                  fs::axial_induced_velocity(x), x > 0.0 && x < 2.0 ? fs::leishman_fit(x) : 0.0,
                  r.rms_inflow / m.v_h,
                  std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count());
      std::fflush(stdout);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "descent_sweep: %s\n", e.what());
    return 1;
  }
}
