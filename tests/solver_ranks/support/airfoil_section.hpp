// SPDX-License-Identifier: MIT
#pragma once
// A 2-D NACA 0012 section in a uniform stream: the blades' sections as the solver sees them,
// steady, for the scheme's spurious drag (issue 23). The section (chord 1, closed trailing edge)
// sits in a disc of far field, meshed in 2-D by Gmsh (sizes from the wall outwards, refined by
// curvature as meshgen refines blades), in a slab between two slip walls filled with
// tetrahedra of those sizes in 3-D, as a blade's are. (One extruded layer of tetrahedra, flat
// where the slab is thin against their size, was tried first: its nearly horizontal faces'
// acoustic dissipation halved the lift as the slab was thinned, 0.46 -> 0.16.) Solver units:
// rho_inf = c_inf = 1.
#include "assembly/residual.hpp"
#include "solver_params/dual_time_params.hpp"

#include <filesystem>
#include <vector>

namespace flightsim::solver::testing {

struct AirfoilMeshSpec {
  double wall_size = 0.25;   // cell size on the section's straight parts / chord (blades' coarse: 1/4)
  double growth = 0.2;       // size grows by this much per unit distance from the wall
  double far_size = 2.0;     // largest cells
  double far_radius = 15.0;  // far-field disc about the quarter chord
  int curvature_points = 12; // elements per 2 pi of the wall's curvature (meshgen's blades: 12)
  double span = 1.0;         // slab thickness / chord
  double te_size = 0.0;      // cell size at the trailing edge (0: the wall size)
};

// Patches: "wall_airfoil", "wall_z" (the two slab faces), "farfield"; volume "fluid".
void write_airfoil_section_mesh(const std::filesystem::path& file, const AirfoilMeshSpec& spec);

struct AirfoilCase {
  AirfoilMeshSpec mesh;
  double mach = 0.5, alpha_deg = 1.25;
  SchemeParams scheme{};
  int start_iterations = 0;   // first this many with the start scheme (e.g. first order), then `scheme`
  Reconstruction start_reconstruction = Reconstruction::first_order;
  int iterations = 400;        // inner iterations of `scheme`, in physical steps of 1e6 (steady), 10 each
  double cfl = 1000.0;
  InnerScheme inner = InnerScheme::lusgs;
  double drop_stop = 1e-10;    // stop once the density residual has dropped by this
};

struct AirfoilResult {
  unsigned cells = 0;
  double cl = 0.0, cd = 0.0;   // per chord and span, on the free stream's dynamic pressure
  double residual_drop = 0.0;  // last / largest RMS density residual (of `scheme`'s iterations)
  int iterations = 0;
  double entropy_max = 0.0;    // max over cells of s/s_inf - 1, s = p / rho^gamma
  double entropy_wall = 0.0;   // its mean over the cells on the section
  double mach_max = 0.0;       // largest local Mach number (above 1: a supersonic pocket, a shock, wave drag)
};

AirfoilResult run_airfoil_section(const AirfoilCase& c);

}  // namespace flightsim::solver::testing
