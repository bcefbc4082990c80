// SPDX-License-Identifier: MIT
// airfoil_section: the 2-D NACA 0012 of support/airfoil_section.hpp flown steady with a chosen
// scheme; prints one JSON line (c_l, c_d, residual drop, entropy). For measuring the scheme's
// spurious drag by hand (issue 23); the tests fly CI-sized versions.
#include "support/airfoil_section.hpp"

#include <CLI/CLI.hpp>

#include <cstdio>

namespace ft = flightsim::solver::testing;
namespace fs = flightsim::solver;

int main(int argc, char** argv) {
  CLI::App app{"2-D NACA 0012 section, steady: c_l, c_d and the residual drop as JSON"};
  ft::AirfoilCase c;
  std::string reconstruction = "limited", gradients = "least_squares";
  app.add_option("--mach", c.mach);
  app.add_option("--alpha", c.alpha_deg, "degrees");
  app.add_option("--wall-size", c.mesh.wall_size, "cell size on the wall / chord");
  app.add_option("--growth", c.mesh.growth);
  app.add_option("--far-size", c.mesh.far_size);
  app.add_option("--far-radius", c.mesh.far_radius);
  app.add_option("--span", c.mesh.span, "slab thickness / chord");
  app.add_option("--curvature-points", c.mesh.curvature_points);
  app.add_option("--te-size", c.mesh.te_size, "cell size at the trailing edge / chord");
  app.add_option("--iterations", c.iterations);
  app.add_option("--start-iterations", c.start_iterations, "first order iterations before the scheme's");
  app.add_option("--cfl", c.cfl);
  app.add_option("--reconstruction", reconstruction)->check(CLI::IsMember({"first_order", "limited", "unlimited"}));
  app.add_option("--gradients", gradients)->check(CLI::IsMember({"least_squares", "least_squares_nodes", "green_gauss", "green_gauss_lsq_corrected"}));
  app.add_option("--entropy-fix", c.scheme.roe.entropy_fix);
  std::string limiter = "barth_jespersen", inner = "lusgs";
  app.add_option("--inner", inner)->check(CLI::IsMember({"lusgs", "rk2"}));
  app.add_option("--limiter", limiter)->check(CLI::IsMember({"barth_jespersen", "venkatakrishnan"}));
  app.add_option("--k", c.scheme.limiter.k, "Venkatakrishnan's K");
  CLI11_PARSE(app, argc, argv);
  c.scheme.reconstruction = reconstruction == "first_order" ? fs::Reconstruction::first_order
                            : reconstruction == "unlimited" ? fs::Reconstruction::unlimited
                                                            : fs::Reconstruction::limited;
  c.inner = inner == "rk2" ? fs::InnerScheme::rk2 : fs::InnerScheme::lusgs;
  c.scheme.limiter.kind =
      limiter == "venkatakrishnan" ? fs::LimiterKind::venkatakrishnan : fs::LimiterKind::barth_jespersen;
  c.scheme.gradients = gradients == "least_squares"         ? fs::GradientScheme::least_squares
                        : gradients == "least_squares_nodes" ? fs::GradientScheme::least_squares_nodes
                        : gradients == "green_gauss"         ? fs::GradientScheme::green_gauss
                                                             : fs::GradientScheme::green_gauss_lsq_corrected;
  try {
    const ft::AirfoilResult r = ft::run_airfoil_section(c);
    std::printf("{\"cells\": %u, \"mach\": %g, \"alpha_deg\": %g, \"wall_size\": %g, \"cl\": %.5f, \"cd\": %.5f, "
                "\"residual_drop\": %.3e, \"iterations\": %d, \"entropy_max\": %.3e, \"entropy_wall_mean\": %.3e, "
                "\"mach_max\": %.3f}\n",
                r.cells, c.mach, c.alpha_deg, c.mesh.wall_size, r.cl, r.cd, r.residual_drop, r.iterations,
                r.entropy_max, r.entropy_wall, r.mach_max);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "airfoil_section: %s\n", e.what());
    return 1;
  } catch (const std::string& gmsh_error) {  // the Gmsh API throws its messages as strings
    std::fprintf(stderr, "airfoil_section: gmsh: %s\n", gmsh_error.c_str());
    return 1;
  }
  return 0;
}
