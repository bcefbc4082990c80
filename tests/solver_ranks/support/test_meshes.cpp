// SPDX-License-Identifier: MIT
#include "support/test_meshes.hpp"

#include "mesh/cell_shapes.hpp"

#include <gmsh.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <array>
#include <atomic>
#include <map>
#include <numbers>
#include <random>
#include <vector>

namespace flightsim::solver::testing {

TempMesh::TempMesh(const std::string& stem) {
  static std::atomic<int> counter{0};
  path_ = std::filesystem::temp_directory_path() /
          (stem + "_" + std::to_string(::getpid()) + "_" + std::to_string(counter++) + ".msh");
}
TempMesh::~TempMesh() {
  std::error_code ec;
  std::filesystem::remove(path_, ec);
}

namespace {
struct Session {
  Session() {
    gmsh::initialize(0, nullptr, false);
    gmsh::option::setNumber("General.Terminal", 0);
  }
  ~Session() { gmsh::finalize(); }
};
// Background size: h_wall on the wall surfaces, growing linearly with the distance from them
// to h_far at dist_max.
void size_from_wall_distance(const std::vector<int>& wall, double h_wall, double h_far, double dist_max) {
  const int dist = gmsh::model::mesh::field::add("Distance");
  gmsh::model::mesh::field::setNumbers(dist, "SurfacesList", std::vector<double>(wall.begin(), wall.end()));
  const int thr = gmsh::model::mesh::field::add("Threshold");
  gmsh::model::mesh::field::setNumber(thr, "InField", dist);
  gmsh::model::mesh::field::setNumber(thr, "SizeMin", h_wall);
  gmsh::model::mesh::field::setNumber(thr, "SizeMax", h_far);
  gmsh::model::mesh::field::setNumber(thr, "DistMin", 0.0);
  gmsh::model::mesh::field::setNumber(thr, "DistMax", dist_max);
  gmsh::model::mesh::field::setAsBackgroundMesh(thr);
  gmsh::option::setNumber("Mesh.MeshSizeExtendFromBoundary", 0);
  gmsh::option::setNumber("Mesh.MeshSizeFromPoints", 0);
}

}  // namespace

void write_box_tetra_mesh(const std::filesystem::path& file, double lx, double ly, double lz, double h,
                          const std::string& boundary) {
  Session s;
  gmsh::model::add("box");
  const int vol = gmsh::model::occ::addBox(0, 0, 0, lx, ly, lz);
  gmsh::model::occ::synchronize();
  gmsh::vectorpair faces;
  gmsh::model::getBoundary({{3, vol}}, faces, false, false, false);
  std::vector<int> face_tags;
  for (const auto& [d, t] : faces) face_tags.push_back(t);
  gmsh::model::setPhysicalName(2, gmsh::model::addPhysicalGroup(2, face_tags), boundary);
  gmsh::model::setPhysicalName(3, gmsh::model::addPhysicalGroup(3, {vol}), "fluid");
  gmsh::option::setNumber("Mesh.CharacteristicLengthMin", h);
  gmsh::option::setNumber("Mesh.CharacteristicLengthMax", h);
  gmsh::option::setNumber("General.NumThreads", 1);
  gmsh::model::mesh::generate(3);
  gmsh::write(file.string());
}

void write_mixed_mesh(const std::filesystem::path& file) {
  // Node N(i,j,k) at (i,j,k), i in 0..3, j,k in 0..1; node 17 at the centre of [0,1]^3.
  auto N = [](int i, int j, int k) { return static_cast<std::size_t>(1 + i + 4 * (j + 2 * k)); };
  std::vector<std::size_t> node_tags;
  std::vector<double> coord;
  for (int k = 0; k < 2; ++k)
    for (int j = 0; j < 2; ++j)
      for (int i = 0; i < 4; ++i) node_tags.push_back(N(i, j, k)), coord.insert(coord.end(), {1.0 * i, 1.0 * j, 1.0 * k});
  node_tags.push_back(17);
  coord.insert(coord.end(), {0.5, 0.5, 0.5});

  // Pyramids: the bases are the faces of the hexahedron [0,1]^3 reversed (so they face the apex).
  const std::array<std::size_t, 8> cube{N(0, 0, 0), N(1, 0, 0), N(1, 1, 0), N(0, 1, 0),
                                        N(0, 0, 1), N(1, 0, 1), N(1, 1, 1), N(0, 1, 1)};
  std::vector<std::size_t> pyr;
  for (const LocalFace& f : hexa_faces) pyr.insert(pyr.end(), {cube[f.node[3]], cube[f.node[2]], cube[f.node[1]], cube[f.node[0]], 17});
  const std::vector<std::size_t> hex{N(1, 0, 0), N(2, 0, 0), N(2, 1, 0), N(1, 1, 0),
                                     N(1, 0, 1), N(2, 0, 1), N(2, 1, 1), N(1, 1, 1)};
  const std::vector<std::size_t> pri{N(2, 0, 0), N(3, 0, 0), N(3, 1, 0), N(2, 0, 1), N(3, 0, 1), N(3, 1, 1),
                                     N(2, 0, 0), N(3, 1, 0), N(2, 1, 0), N(2, 0, 1), N(3, 1, 1), N(2, 1, 1)};

  // Boundary faces: cell faces that appear once; x = 0 or x = 3 -> farfield, else wall.
  std::map<std::vector<std::size_t>, std::pair<int, std::vector<std::size_t>>> count;
  auto add_faces = [&](const std::vector<std::size_t>& nodes, CellShape shape) {
    const int nn = n_cell_nodes(shape);
    for (std::size_t e = 0; e < nodes.size() / nn; ++e)
      for (const LocalFace& f : local_faces(shape)) {
        std::vector<std::size_t> fn;
        for (int k = 0; k < f.n_nodes; ++k) fn.push_back(nodes[nn * e + f.node[k]]);
        auto key = fn;
        std::sort(key.begin(), key.end());
        auto& c = count[key];
        ++c.first;
        c.second = fn;
      }
  };
  add_faces(pyr, CellShape::pyramid);
  add_faces(hex, CellShape::hexa);
  add_faces(pri, CellShape::prism);
  std::vector<std::size_t> tri[2], quad[2];  // [0] wall, [1] farfield
  for (const auto& [key, c] : count) {
    if (c.first != 1) continue;
    double x = 0;
    for (auto t : c.second) x += t == 17 ? 0.5 : static_cast<double>((t - 1) % 4);
    x /= static_cast<double>(c.second.size());
    const int g = (x == 0.0 || x == 3.0) ? 1 : 0;
    auto& dst = c.second.size() == 3 ? tri[g] : quad[g];
    dst.insert(dst.end(), c.second.begin(), c.second.end());
  }

  Session s;
  gmsh::model::add("mixed");
  gmsh::model::addDiscreteEntity(3, 1);
  gmsh::model::mesh::addNodes(3, 1, node_tags, coord);
  std::size_t next = 1;
  auto tags = [&](std::size_t n) {
    std::vector<std::size_t> t(n);
    for (auto& x : t) x = next++;
    return t;
  };
  gmsh::model::mesh::addElementsByType(1, 7, tags(6), pyr);
  gmsh::model::mesh::addElementsByType(1, 5, tags(1), hex);
  gmsh::model::mesh::addElementsByType(1, 6, tags(2), pri);
  for (int g = 0; g < 2; ++g) {
    gmsh::model::addDiscreteEntity(2, g + 1);
    if (!tri[g].empty()) gmsh::model::mesh::addElementsByType(g + 1, 2, tags(tri[g].size() / 3), tri[g]);
    if (!quad[g].empty()) gmsh::model::mesh::addElementsByType(g + 1, 3, tags(quad[g].size() / 4), quad[g]);
  }
  gmsh::model::setPhysicalName(2, gmsh::model::addPhysicalGroup(2, {1}), "wall_box");
  gmsh::model::setPhysicalName(2, gmsh::model::addPhysicalGroup(2, {2}), "farfield");
  gmsh::model::setPhysicalName(3, gmsh::model::addPhysicalGroup(3, {1}), "fluid");
  gmsh::write(file.string());
}

void write_kuhn_tetra_box(const std::filesystem::path& file, double lx, double ly, double lz, int nx, int ny, int nz,
                          double jitter, const std::string& boundary, const std::string& z_sides) {
  auto id = [&](int i, int j, int k) { return static_cast<std::size_t>(1 + i + (nx + 1) * (j + (ny + 1) * k)); };
  std::mt19937 rng(12345);
  std::uniform_real_distribution<double> u(-jitter, jitter);
  const double h[3] = {lx / nx, ly / ny, lz / nz};
  std::vector<std::size_t> node_tags;
  std::vector<double> coord;
  for (int k = 0; k <= nz; ++k)
    for (int j = 0; j <= ny; ++j)
      for (int i = 0; i <= nx; ++i) {
        const int idx[3] = {i, j, k}, n[3] = {nx, ny, nz};
        node_tags.push_back(id(i, j, k));
        for (int d = 0; d < 3; ++d) {
          const double shift = (idx[d] > 0 && idx[d] < n[d]) ? u(rng) : 0.0;  // boundary nodes stay on the box
          coord.push_back((idx[d] + shift) * h[d]);
        }
      }
  auto x_of = [&](std::size_t tag, int d) { return coord[3 * (tag - 1) + d]; };
  std::vector<std::size_t> tets;
  const int perm[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i)
        for (const auto& p : perm) {
          int c[3] = {i, j, k};
          std::array<std::size_t, 4> t{};
          t[0] = id(c[0], c[1], c[2]);
          for (int s = 0; s < 3; ++s) ++c[p[s]], t[s + 1] = id(c[0], c[1], c[2]);
          double a[3], b[3], e[3];
          for (int d = 0; d < 3; ++d)
            a[d] = x_of(t[1], d) - x_of(t[0], d), b[d] = x_of(t[2], d) - x_of(t[0], d), e[d] = x_of(t[3], d) - x_of(t[0], d);
          const double vol = a[0] * (b[1] * e[2] - b[2] * e[1]) - a[1] * (b[0] * e[2] - b[2] * e[0]) +
                             a[2] * (b[0] * e[1] - b[1] * e[0]);
          if (vol < 0) std::swap(t[1], t[2]);
          tets.insert(tets.end(), t.begin(), t.end());
        }
  // Boundary triangles: tetra faces seen once.
  std::map<std::array<std::size_t, 3>, std::pair<int, std::array<std::size_t, 3>>> count;
  for (std::size_t e = 0; e < tets.size() / 4; ++e)
    for (const LocalFace& f : tetra_faces) {
      std::array<std::size_t, 3> fn{tets[4 * e + f.node[0]], tets[4 * e + f.node[1]], tets[4 * e + f.node[2]]};
      auto key = fn;
      std::sort(key.begin(), key.end());
      auto& c = count[key];
      ++c.first;
      c.second = fn;
    }
  std::vector<std::size_t> tri[2];  // [0] boundary, [1] z sides
  for (const auto& [key, c] : count) {
    if (c.first != 1) continue;
    bool at_z0 = true, at_z1 = true;
    for (const auto t : c.second) at_z0 = at_z0 && x_of(t, 2) == 0.0, at_z1 = at_z1 && x_of(t, 2) == lz;
    const int g = (!z_sides.empty() && (at_z0 || at_z1)) ? 1 : 0;
    tri[g].insert(tri[g].end(), c.second.begin(), c.second.end());
  }
  Session s;
  gmsh::model::add("kuhn");
  gmsh::model::addDiscreteEntity(3, 1);
  gmsh::model::mesh::addNodes(3, 1, node_tags, coord);
  std::vector<std::size_t> tags(tets.size() / 4);
  std::size_t next = 1;
  for (auto& t : tags) t = next++;
  gmsh::model::mesh::addElementsByType(1, 4, tags, tets);
  for (int g = 0; g < 2; ++g) {
    if (tri[g].empty()) continue;
    gmsh::model::addDiscreteEntity(2, g + 1);
    std::vector<std::size_t> ft(tri[g].size() / 3);
    for (auto& t : ft) t = next++;
    gmsh::model::mesh::addElementsByType(g + 1, 2, ft, tri[g]);
    gmsh::model::setPhysicalName(2, gmsh::model::addPhysicalGroup(2, {g + 1}), g == 0 ? boundary : z_sides);
  }
  gmsh::model::setPhysicalName(3, gmsh::model::addPhysicalGroup(3, {1}), "fluid");
  gmsh::write(file.string());
}

void write_sphere_in_box(const std::filesystem::path& file, double a, double r, double h_wall, double h_far) {
  Session s;
  gmsh::model::add("sphere_box");
  const int box = gmsh::model::occ::addBox(-a, -a, -a, 2 * a, 2 * a, 2 * a);
  const int ball = gmsh::model::occ::addSphere(0, 0, 0, r);
  gmsh::vectorpair out;
  std::vector<gmsh::vectorpair> map;
  gmsh::model::occ::cut({{3, box}}, {{3, ball}}, out, map);
  gmsh::model::occ::synchronize();
  gmsh::vectorpair faces;
  gmsh::model::getBoundary(out, faces, false, false, false);
  std::vector<int> wall, far;
  for (const auto& [d, t] : faces) {
    double x0, y0, z0, x1, y1, z1;
    gmsh::model::getBoundingBox(d, t, x0, y0, z0, x1, y1, z1);
    (std::max({std::abs(x0), std::abs(x1), std::abs(y0), std::abs(y1)}) < 0.5 * (a + r) ? wall : far).push_back(t);
  }
  gmsh::model::setPhysicalName(2, gmsh::model::addPhysicalGroup(2, wall), "wall");
  gmsh::model::setPhysicalName(2, gmsh::model::addPhysicalGroup(2, far), "farfield");
  gmsh::model::setPhysicalName(3, gmsh::model::addPhysicalGroup(3, {out[0].second}), "fluid");
  size_from_wall_distance(wall, h_wall, h_far, a - r);
  gmsh::option::setNumber("Mesh.MeshSizeFromCurvature", 0);
  gmsh::option::setNumber("General.NumThreads", 1);
  gmsh::model::mesh::generate(3);
  gmsh::write(file.string());
}

void write_spheroid_in_sphere(const std::filesystem::path& file, double a, double b, double far_radius, double h_wall,
                              double growth, double h_far, bool halves) {
  Session s;
  gmsh::model::add("spheroid");
  namespace occ = gmsh::model::occ;
  const int body = occ::addSphere(0, 0, 0, a);
  occ::dilate({{3, body}}, 0, 0, 0, 1.0, b / a, b / a);
  gmsh::vectorpair solid{{3, body}};
  if (halves) {  // cut by the plane y = 0 (a disk in the x-z plane): two solids, two faces
    const int disk = occ::addDisk(0, 0, 0, 2.0 * a, 2.0 * a);
    occ::rotate({{2, disk}}, 0, 0, 0, 1, 0, 0, 0.5 * std::numbers::pi);
    gmsh::vectorpair pieces;
    std::vector<gmsh::vectorpair> parents;
    occ::fragment({{3, body}}, {{2, disk}}, pieces, parents);
    solid.clear();
    gmsh::vectorpair ring;  // the disk outside the body
    for (const auto& [d, t] : pieces) (d == 3 ? solid : ring).emplace_back(d, t);
    occ::remove(ring, true);
  }
  const int outer = occ::addSphere(0, 0, 0, far_radius);
  gmsh::vectorpair fluid;
  std::vector<gmsh::vectorpair> map;
  occ::cut({{3, outer}}, solid, fluid, map);
  occ::synchronize();
  gmsh::vectorpair faces;
  gmsh::model::getBoundary(fluid, faces, false, false, false);
  std::vector<int> wall, far, top, bottom;
  for (const auto& [d, t] : faces) {
    double x0, y0, z0, x1, y1, z1;
    gmsh::model::getBoundingBox(d, t, x0, y0, z0, x1, y1, z1);
    (x1 - x0 < far_radius ? wall : far).push_back(std::abs(t));
    if (x1 - x0 < far_radius) (y0 + y1 > 0.0 ? top : bottom).push_back(std::abs(t));
  }
  if (halves) {
    gmsh::model::setPhysicalName(2, gmsh::model::addPhysicalGroup(2, top), "wall_body_top");
    gmsh::model::setPhysicalName(2, gmsh::model::addPhysicalGroup(2, bottom), "wall_body_bottom");
  } else {
    gmsh::model::setPhysicalName(2, gmsh::model::addPhysicalGroup(2, wall), "wall_body");
  }
  gmsh::model::setPhysicalName(2, gmsh::model::addPhysicalGroup(2, far), "farfield");
  gmsh::model::setPhysicalName(3, gmsh::model::addPhysicalGroup(3, {fluid[0].second}), "fluid");
  size_from_wall_distance(wall, h_wall, h_far, (h_far - h_wall) / growth);
  gmsh::option::setNumber("Mesh.MeshSizeFromCurvature", 24);
  gmsh::option::setNumber("General.NumThreads", 1);
  gmsh::option::setNumber("Mesh.RandomSeed", 1);
  gmsh::model::mesh::generate(3);
  gmsh::write(file.string());
}

}  // namespace flightsim::solver::testing
