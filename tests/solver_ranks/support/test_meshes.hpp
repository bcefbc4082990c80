// SPDX-License-Identifier: MIT
#pragma once
// Small meshes generated in the tests through the Gmsh API (never committed), written to a
// temporary .msh v4 file that the solver then reads like any user mesh.
#include <filesystem>
#include <string>

namespace flightsim::solver::testing {

// A temporary file removed on destruction.
class TempMesh {
 public:
  explicit TempMesh(const std::string& stem);
  ~TempMesh();
  TempMesh(const TempMesh&) = delete;
  TempMesh& operator=(const TempMesh&) = delete;
  [[nodiscard]] const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

// Box [0,lx]x[0,ly]x[0,lz] of Gmsh tetrahedra of size about h; all six sides in one physical
// surface named `boundary`, the volume in physical volume "fluid".
void write_box_tetra_mesh(const std::filesystem::path& file, double lx, double ly, double lz, double h,
                          const std::string& boundary);

// Box [0,3]x[0,1]x[0,1] built by hand: six pyramids on [0,1], one hexahedron on [1,2], two
// prisms on [2,3]. Sides x = 0 and x = 3 are "farfield", the rest "wall_box".
void write_mixed_mesh(const std::filesystem::path& file);

// Box [0,lx]x[0,ly]x[0,lz] of nx*ny*nz hexahedra, each split into six tetrahedra about its main
// diagonal (Kuhn), interior nodes moved randomly by up to `jitter` of the spacing (seeded, so
// reproducible): skewed faces without the slivers of a Delaunay mesh. Physical surface
// `boundary` on all sides, or on all but z = 0 and z = lz if `z_sides` names a group for those.
void write_kuhn_tetra_box(const std::filesystem::path& file, double lx, double ly, double lz, int nx, int ny, int nz,
                          double jitter, const std::string& boundary, const std::string& z_sides = "");

// Sphere of radius r at the origin ("wall") inside the box [-a,a]^3 ("farfield"), tetrahedra of
// size h_wall on the sphere growing to h_far at the box.
void write_sphere_in_box(const std::filesystem::path& file, double a, double r, double h_wall, double h_far);

// Prolate spheroid with semi-axes a (along x) and b = c ("wall_body") inside a sphere of radius
// far_radius ("farfield"): size h_wall on the body growing by `growth` per unit distance to h_far.
// halves: its wall in two groups, "wall_body_top" (y > 0) and "wall_body_bottom" (two parts).
void write_spheroid_in_sphere(const std::filesystem::path& file, double a, double b, double far_radius, double h_wall,
                              double growth, double h_far, bool halves = false);

}  // namespace flightsim::solver::testing
