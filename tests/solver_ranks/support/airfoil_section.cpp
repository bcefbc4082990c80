// SPDX-License-Identifier: MIT
#include "support/airfoil_section.hpp"

#include "mesh/gmsh_reader.hpp"
#include "numerics/eos.hpp"
#include "support/test_meshes.hpp"
#include "time/flow_solver.hpp"

#include <gmsh.h>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace flightsim::solver::testing {

namespace {

// NACA 0012 half thickness, closed trailing edge (a4 = -0.1036), as meshgen's blades.
double half_thickness(double x) {
  return 0.6 * (0.2969 * std::sqrt(x) - 0.1260 * x - 0.3516 * x * x + 0.2843 * x * x * x - 0.1036 * x * x * x * x);
}

struct GmshSession {
  GmshSession() {
    gmsh::initialize(0, nullptr, false);
    gmsh::option::setNumber("General.Terminal", 0);
  }
  ~GmshSession() { gmsh::finalize(); }
};

// A size field: h0 at distance 0 of `distance`, growing by spec.growth per unit to spec.far_size.
int growing_size(int distance, double h0, const AirfoilMeshSpec& spec) {
  const int thr = gmsh::model::mesh::field::add("Threshold");
  gmsh::model::mesh::field::setNumber(thr, "InField", distance);
  gmsh::model::mesh::field::setNumber(thr, "SizeMin", h0);
  gmsh::model::mesh::field::setNumber(thr, "SizeMax", spec.far_size);
  gmsh::model::mesh::field::setNumber(thr, "DistMin", 0.0);
  gmsh::model::mesh::field::setNumber(thr, "DistMax", (spec.far_size - h0) / spec.growth);
  return thr;
}

double rms(const std::vector<double>& r, const GridGeometry& g, CellIdx n) {
  double s = 0.0;
  for (CellIdx i = 0; i < n; ++i) s += (r[i] / g.volume[i]) * (r[i] / g.volume[i]);
  return std::sqrt(s / n);
}

}  // namespace

void write_airfoil_section_mesh(const std::filesystem::path& file, const AirfoilMeshSpec& spec) {
  GmshSession session;
  gmsh::model::add("airfoil_section");
  namespace occ = gmsh::model::occ;
  constexpr int n = 61;  // points per side, cosine-spaced
  std::vector<int> upper, lower;
  const int le = occ::addPoint(0, 0, 0), te = occ::addPoint(1, 0, 0);
  upper.push_back(le), lower.push_back(le);
  for (int k = 1; k < n - 1; ++k) {
    const double x = 0.5 * (1.0 - std::cos(std::numbers::pi * k / (n - 1)));
    upper.push_back(occ::addPoint(x, half_thickness(x), 0));
    lower.push_back(occ::addPoint(x, -half_thickness(x), 0));
  }
  upper.push_back(te), lower.push_back(te);
  const int cu = occ::addBSpline(upper), cl = occ::addBSpline(lower);
  const int section = occ::addCurveLoop({cu, -cl});
  const int circle = occ::addCircle(0.25, 0, 0, spec.far_radius);
  const int outer = occ::addCurveLoop({circle});
  const int surface = occ::addPlaneSurface({outer, section});
  gmsh::vectorpair out;
  const double span = spec.span;
  occ::extrude({{2, surface}}, 0, 0, span, out);
  occ::synchronize();
  int volume = 0;
  for (const auto& [d, t] : out)
    if (d == 3) volume = t;
  gmsh::vectorpair faces;
  gmsh::model::getBoundary({{3, volume}}, faces, false, false, false);
  std::vector<int> wall, slab, far;
  for (const auto& [d, t] : faces) {
    double x0, y0, z0, x1, y1, z1;
    gmsh::model::getBoundingBox(d, t, x0, y0, z0, x1, y1, z1);
    if (z1 - z0 < 0.5 * span) slab.push_back(t);  // (OCC pads bounding boxes)
    else if (std::max({std::abs(x0), std::abs(x1), std::abs(y0), std::abs(y1)}) < 2.0) wall.push_back(t);
    else far.push_back(t);
  }
  gmsh::model::setPhysicalName(2, gmsh::model::addPhysicalGroup(2, wall), "wall_airfoil");
  gmsh::model::setPhysicalName(2, gmsh::model::addPhysicalGroup(2, slab), "wall_z");
  gmsh::model::setPhysicalName(2, gmsh::model::addPhysicalGroup(2, far), "farfield");
  gmsh::model::setPhysicalName(3, gmsh::model::addPhysicalGroup(3, {volume}), "fluid");
  const int dist = gmsh::model::mesh::field::add("Distance");
  gmsh::model::mesh::field::setNumbers(dist, "SurfacesList", std::vector<double>(wall.begin(), wall.end()));
  const int thr = growing_size(dist, spec.wall_size, spec);
  int background = thr;
  if (spec.te_size > 0.0 && spec.te_size < spec.wall_size) {  // the trailing edge's line across the slab
    gmsh::vectorpair te_line;
    std::vector<int> te_curves;
    gmsh::model::getEntitiesInBoundingBox(1.0 - 1e-6, -1e-6, -1e-6, 1.0 + 1e-6, 1e-6, span + 1e-6, te_line, 1);
    for (const auto& [d, t] : te_line) te_curves.push_back(t);
    const int te_dist = gmsh::model::mesh::field::add("Distance");
    gmsh::model::mesh::field::setNumbers(te_dist, "CurvesList", std::vector<double>(te_curves.begin(), te_curves.end()));
    const int te_thr = growing_size(te_dist, spec.te_size, spec);
    background = gmsh::model::mesh::field::add("Min");
    gmsh::model::mesh::field::setNumbers(background, "FieldsList", {double(thr), double(te_thr)});
  }
  gmsh::model::mesh::field::setAsBackgroundMesh(background);
  gmsh::option::setNumber("Mesh.MeshSizeExtendFromBoundary", 0);
  gmsh::option::setNumber("Mesh.MeshSizeFromPoints", 0);
  gmsh::option::setNumber("Mesh.MeshSizeFromCurvature", spec.curvature_points);
  gmsh::option::setNumber("Mesh.MeshSizeMin", 0.02 * spec.wall_size);
  gmsh::option::setNumber("General.NumThreads", 1);
  gmsh::option::setNumber("Mesh.RandomSeed", 1);
  gmsh::model::mesh::generate(3);
  gmsh::write(file.string());
}

AirfoilResult run_airfoil_section(const AirfoilCase& c) {
  TempMesh file("airfoil_section");
  write_airfoil_section_mesh(file.path(), c.mesh);
  const Mesh mesh = load_gmsh_mesh(file.path());
  const double a = c.alpha_deg * std::numbers::pi / 180.0, gamma = c.scheme.roe.gamma;
  const Primitive inf{1.0, c.mach * std::cos(a), c.mach * std::sin(a), 0.0, 1.0 / gamma};
  constexpr int chunk = 10;
  DualTimeParams time{.inner = c.inner, .cfl = c.cfl, .max_inner = chunk, .tolerance = 1e-30};
  time.second_order_time = false;
  SchemeParams start_scheme = c.scheme;
  start_scheme.reconstruction = c.start_reconstruction;
  FlowSolver solver(mesh, start_scheme, time, {inf});
  solver.set_pose({});
  solver.set_state([&](double, double, double) { return inf; });
  for (int done = 0; done < c.start_iterations; done += chunk) (void)solver.advance(1e6, {});
  solver.set_reconstruction(c.scheme.reconstruction);
  const GridGeometry& g = solver.geometry();
  AirfoilResult r;
  r.cells = mesh.n_cells();
  // The first residual of a uniform start is the wall's alone; the drop is taken from the
  // largest residual seen (the start-up's), as solvers of this kind report it.
  double first = 0.0;
  for (int done = 0; done < c.iterations; done += chunk) {
    (void)solver.advance(1e6, {});
    const double now = rms(solver.steady_residual().c[0], g, mesh.n_owned);
    first = std::max(first, now);
    r.residual_drop = now / first;
    r.iterations = done + chunk;
    if (r.residual_drop < c.drop_stop) break;
  }
  std::size_t wall = 0;
  for (std::size_t k = 0; k < mesh.patches.size(); ++k)
    if (mesh.patches[k].name == "wall_airfoil") wall = k;
  const Vec3 f = solver.wall_forces({0.25, 0.0, 0.0})[wall].force_inertial;
  double span_z = 0.0;
  for (double z : g.nodes.z) span_z = std::max(span_z, z);
  const double q_area = 0.5 * c.mach * c.mach * span_z;  // rho_inf = 1, chord 1
  // wall_forces: sum p_w n A with n into the body, the force on the section.
  r.cd = (f.x * std::cos(a) + f.y * std::sin(a)) / q_area;
  r.cl = (-f.x * std::sin(a) + f.y * std::cos(a)) / q_area;
  const double s_inf = inf.p / std::pow(inf.rho, gamma);
  std::vector<char> on_wall(mesh.n_cells(), 0);
  for (FaceIdx k = mesh.patches[wall].begin; k < mesh.patches[wall].end; ++k) on_wall[mesh.faces.owner[k]] = 1;
  double wall_sum = 0.0;
  int wall_cells = 0;
  for (CellIdx i = 0; i < mesh.n_owned; ++i) {
    const Primitive q = solver.primitive(i);
    const double ds = q.p / std::pow(q.rho, gamma) / s_inf - 1.0;
    r.entropy_max = std::max(r.entropy_max, ds);
    r.mach_max = std::max(r.mach_max, norm(velocity(q)) / sound_speed(q, {.gamma = gamma}));
    if (on_wall[i]) wall_sum += ds, ++wall_cells;
  }
  r.entropy_wall = wall_cells > 0 ? wall_sum / wall_cells : 0.0;
  return r;
}

}  // namespace flightsim::solver::testing
