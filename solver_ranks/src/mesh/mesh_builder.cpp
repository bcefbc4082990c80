// SPDX-License-Identifier: MIT
#include "mesh/mesh_builder.hpp"

#include "mesh_naming/naming.hpp"

#include "mesh/polygon_geometry.hpp"
#include "mesh/rcm.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>
#include <numeric>
#include <sstream>
#include <tuple>

namespace flightsim::solver {

namespace {

constexpr NodeIdx no_node = std::numeric_limits<NodeIdx>::max();
constexpr std::size_t max_listed_errors = 20;

using FaceKey = std::array<NodeIdx, 4>;  // sorted node ids, no_node-padded

FaceKey make_key(int n, const NodeIdx* nodes) {
  FaceKey k{no_node, no_node, no_node, no_node};
  for (int i = 0; i < n; ++i) {  // insertion sort of at most 4 ids
    NodeIdx v = nodes[i];
    int j = i;
    for (; j > 0 && k[j - 1] > v; --j) k[j] = k[j - 1];
    k[j] = v;
  }
  return k;
}

struct CellFaceRef {
  FaceKey key;
  CellIdx cell;
  std::uint8_t local;
};

class ErrorList {
 public:
  template <class... T>
  void add(const T&... parts) {
    ++count_;
    if (count_ > max_listed_errors) return;
    (text_ << ... << parts);
    text_ << '\n';
  }
  void throw_if_any(const char* what) const {
    if (count_ == 0) return;
    std::ostringstream s;
    s << what << ": " << count_ << " problem(s)\n" << text_.str();
    if (count_ > max_listed_errors) s << "... (" << count_ - max_listed_errors << " more)\n";
    throw MeshError(s.str());
  }

 private:
  std::size_t count_ = 0;
  std::ostringstream text_;
};

struct Point {
  double x, y, z;
};
std::ostream& operator<<(std::ostream& o, const Point& p) {
  return o << '(' << p.x << ", " << p.y << ", " << p.z << ')';
}
Point as_point(const Vec3& v) { return {v.x, v.y, v.z}; }

Vec3 node_at(const NodeSoA& n, NodeIdx i) { return {n.x[i], n.y[i], n.z[i]}; }

struct VolumeCentroid {
  double volume;
  Vec3 centroid;
};

// Signed volume and centroid from the outward-ordered faces, tetrahedra from the vertex mean.
VolumeCentroid cell_volume_centroid(const RawCell& c, const NodeSoA& nodes) {
  const int nn = n_cell_nodes(c.shape);
  const Vec3 o = vertex_mean(nn, [&](int k) { return node_at(nodes, c.nodes[k]); });
  double v = 0.0;
  Vec3 m{};
  auto add_tet = [&](const Vec3& a, const Vec3& b, const Vec3& d) {
    const double t = dot(a - o, cross(b - o, d - o)) / 6.0;
    v += t;
    m += (t / 4.0) * (o + a + b + d);
  };
  for (const LocalFace& f : local_faces(c.shape)) {
    auto p = [&](int k) { return node_at(nodes, c.nodes[f.node[k]]); };
    if (f.n_nodes == 3) {
      add_tet(p(0), p(1), p(2));
    } else {
      const Vec3 fm = vertex_mean(f.n_nodes, p);
      for (int k = 0; k < f.n_nodes; ++k) add_tet(fm, p(k), p((k + 1) % f.n_nodes));
    }
  }
  return {v, v != 0.0 ? (1.0 / v) * m : o};
}

double cell_extent(const RawCell& c, const NodeSoA& nodes) {
  double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
  for (int k = 0; k < n_cell_nodes(c.shape); ++k) {
    const Vec3 p = node_at(nodes, c.nodes[k]);
    const double q[3] = {p.x, p.y, p.z};
    for (int d = 0; d < 3; ++d) lo[d] = std::min(lo[d], q[d]), hi[d] = std::max(hi[d], q[d]);
  }
  return std::max({hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]});
}

}  // namespace

std::uint64_t mesh_fingerprint(const Mesh& m) {
  std::uint64_t h = 1469598103934665603ull;  // FNV-1a over sizes, volumes and face owners
  auto mix = [&h](std::uint64_t v) {
    for (int b = 0; b < 8; ++b) h = (h ^ ((v >> (8 * b)) & 0xffu)) * 1099511628211ull;
  };
  mix(m.n_cells()), mix(m.n_faces()), mix(m.n_nodes()), mix(m.patches.size());
  for (const double v : m.cells.volume) mix(std::bit_cast<std::uint64_t>(v));
  for (const CellIdx o : m.faces.owner) mix(o);
  for (const Patch& p : m.patches) mix(p.end - p.begin);
  return h;
}

std::vector<ZoneIdx> node_zones(const Mesh& mesh) {
  constexpr ZoneIdx unused = 0xfffe;
  std::vector<ZoneIdx> z(mesh.n_nodes(), unused);
  for (CellIdx c = 0; c < mesh.n_cells(); ++c)
    for (std::uint32_t k = mesh.cells.node_offset[c]; k < mesh.cells.node_offset[c + 1]; ++k) {
      ZoneIdx& v = z[mesh.cells.nodes[k]];
      v = v == unused || v == mesh.cells.zone[c] ? mesh.cells.zone[c] : shared_zone_node;
    }
  for (ZoneIdx& v : z)
    if (v == unused) v = 0;  // a node of no cell: moves with the first zone
  return z;
}

bool boundary_kind_from_name(const std::string& name, BoundaryKind& kind) {
  namespace names = mesh_naming;
  if (name.starts_with(names::wall_prefix)) return kind = BoundaryKind::wall, true;
  if (name.starts_with(names::farfield_name)) return kind = BoundaryKind::farfield, true;
  if (name.starts_with(names::interface_prefix)) return kind = BoundaryKind::interface, true;
  return false;
}

Mesh build_mesh(const RawMesh& raw, const MeshBuildOptions& opt) {
  const auto n_cells = static_cast<CellIdx>(raw.cells.size());
  ErrorList errors;
  if (n_cells == 0) errors.add("the mesh has no 3-D cells");

  // 1. Cell checks: positive, non-degenerate volume.
  std::vector<VolumeCentroid> vc(n_cells);
  for (CellIdx c = 0; c < n_cells; ++c) {
    vc[c] = cell_volume_centroid(raw.cells[c], raw.nodes);
    const double h = cell_extent(raw.cells[c], raw.nodes);
    constexpr double degenerate_ratio = 1e-12;  // V / h^3 below this: flat or collapsed
    if (vc[c].volume < -degenerate_ratio * h * h * h)
      errors.add("inverted ", shape_name(raw.cells[c].shape), " element ", raw.cells[c].tag, " at ",
                 as_point(vc[c].centroid), ": volume ", vc[c].volume);
    else if (vc[c].volume <= degenerate_ratio * h * h * h)
      errors.add("degenerate ", shape_name(raw.cells[c].shape), " element ", raw.cells[c].tag, " at ",
                 as_point(vc[c].centroid), ": volume ", vc[c].volume, " for size ", h);
  }
  errors.throw_if_any("invalid cells");

  // 2. Match cell faces by their sorted node sets.
  std::vector<CellFaceRef> refs;
  for (CellIdx c = 0; c < n_cells; ++c) {
    const auto faces = local_faces(raw.cells[c].shape);
    for (std::uint8_t l = 0; l < faces.size(); ++l) {
      NodeIdx fn[4];
      for (int k = 0; k < faces[l].n_nodes; ++k) fn[k] = raw.cells[c].nodes[faces[l].node[k]];
      refs.push_back({make_key(faces[l].n_nodes, fn), c, l});
    }
  }
  std::sort(refs.begin(), refs.end(), [](const CellFaceRef& a, const CellFaceRef& b) {
    return std::tie(a.key, a.cell, a.local) < std::tie(b.key, b.cell, b.local);
  });
  struct Pair {
    CellFaceRef a, b;
  };
  std::vector<Pair> pairs;
  std::vector<CellFaceRef> open;
  for (std::size_t i = 0; i < refs.size();) {
    std::size_t j = i + 1;
    while (j < refs.size() && refs[j].key == refs[i].key) ++j;
    if (j - i == 1) {
      open.push_back(refs[i]);
    } else if (j - i == 2) {
      pairs.push_back({refs[i], refs[i + 1]});
    } else {
      errors.add("face shared by ", j - i, " cells (elements ", raw.cells[refs[i].cell].tag, ", ",
                 raw.cells[refs[i + 1].cell].tag, ", ", raw.cells[refs[i + 2].cell].tag, ") at node ",
                 as_point(node_at(raw.nodes, refs[i].key[0])));
    }
    i = j;
  }
  errors.throw_if_any("non-manifold mesh");

  // 3. Cell numbering: reverse Cuthill-McKee on the face graph.
  std::vector<CellIdx> new_of_old(n_cells);
  std::iota(new_of_old.begin(), new_of_old.end(), CellIdx{0});
  if (opt.renumber_cells) {
    std::vector<std::uint32_t> offset(n_cells + 1, 0), adjacent(2 * pairs.size());
    for (const Pair& p : pairs) ++offset[p.a.cell + 1], ++offset[p.b.cell + 1];
    std::partial_sum(offset.begin(), offset.end(), offset.begin());
    std::vector<std::uint32_t> fill(offset.begin(), offset.end() - 1);
    for (const Pair& p : pairs) adjacent[fill[p.a.cell]++] = p.b.cell, adjacent[fill[p.b.cell]++] = p.a.cell;
    new_of_old = reverse_cuthill_mckee(offset, adjacent);
  }

  Mesh mesh;
  mesh.nodes = raw.nodes;
  mesh.cells.volume.resize(n_cells);
  mesh.cells.cx.resize(n_cells);
  mesh.cells.cy.resize(n_cells);
  mesh.cells.cz.resize(n_cells);
  mesh.cells.gmsh_tag.resize(n_cells);
  mesh.cells.zone.resize(n_cells);
  mesh.cells.shape.resize(n_cells);
  mesh.cells.node_offset.assign(n_cells + 1, 0);
  for (CellIdx c = 0; c < n_cells; ++c) {
    const CellIdx nc = new_of_old[c];
    mesh.cells.volume[nc] = vc[c].volume;
    mesh.cells.cx[nc] = vc[c].centroid.x;
    mesh.cells.cy[nc] = vc[c].centroid.y;
    mesh.cells.cz[nc] = vc[c].centroid.z;
    mesh.cells.gmsh_tag[nc] = raw.cells[c].tag;
    mesh.cells.zone[nc] = raw.cells[c].zone;
    mesh.cells.shape[nc] = raw.cells[c].shape;
    mesh.cells.node_offset[nc + 1] = static_cast<std::uint32_t>(n_cell_nodes(raw.cells[c].shape));
  }
  std::partial_sum(mesh.cells.node_offset.begin(), mesh.cells.node_offset.end(), mesh.cells.node_offset.begin());
  mesh.cells.nodes.resize(mesh.cells.node_offset.back());
  for (CellIdx c = 0; c < n_cells; ++c)
    std::copy_n(raw.cells[c].nodes.begin(), n_cell_nodes(raw.cells[c].shape),
                mesh.cells.nodes.begin() + mesh.cells.node_offset[new_of_old[c]]);
  mesh.cells.global_id.resize(n_cells);
  std::iota(mesh.cells.global_id.begin(), mesh.cells.global_id.end(), std::uint64_t{0});
  mesh.zones = raw.zones;
  mesh.node_zone = node_zones(mesh);
  mesh.n_owned = n_cells;

  // 4. Boundary groups: match open cell faces to named boundary elements.
  std::vector<BoundaryKind> group_kind(raw.groups.size(), BoundaryKind::wall);
  for (std::size_t g = 0; g < raw.groups.size(); ++g)
    if (!boundary_kind_from_name(raw.groups[g].name, group_kind[g]))
      errors.add("boundary group \"", raw.groups[g].name,
                 "\" has an unknown kind (names must start with one of: wall, farfield, interface)");
  std::vector<std::pair<FaceKey, std::uint32_t>> named;  // key -> group
  for (std::uint32_t g = 0; g < raw.groups.size(); ++g)
    for (const RawFace& f : raw.groups[g].faces) named.emplace_back(make_key(f.n_nodes, f.nodes.data()), g);
  std::sort(named.begin(), named.end());
  constexpr std::uint32_t no_group = std::numeric_limits<std::uint32_t>::max();
  std::vector<std::uint32_t> open_group(open.size(), no_group);
  for (std::size_t i = 0; i < open.size(); ++i) {
    const auto it = std::lower_bound(named.begin(), named.end(), std::make_pair(open[i].key, std::uint32_t{0}));
    if (it != named.end() && it->first == open[i].key) {
      open_group[i] = it->second;
      if (std::next(it) != named.end() && std::next(it)->first == open[i].key)
        errors.add("boundary face in two groups (\"", raw.groups[it->second].name, "\" and \"",
                   raw.groups[std::next(it)->second].name, "\") at node ",
                   as_point(node_at(raw.nodes, open[i].key[0])));
    } else {
      const RawCell& c = raw.cells[open[i].cell];
      const LocalFace& lf = local_faces(c.shape)[open[i].local];
      const Vec3 centre = vertex_mean(lf.n_nodes, [&](int k) { return node_at(raw.nodes, c.nodes[lf.node[k]]); });
      errors.add("unnamed boundary face of ", shape_name(c.shape), " element ", c.tag, " at ", as_point(centre),
                 " (open cell, or a boundary face in no physical group)");
    }
  }
  for (const auto& [key, g] : named)  // open is sorted by key (built from the sorted refs)
    if (!std::binary_search(open.begin(), open.end(), CellFaceRef{key, 0, 0},
                            [](const CellFaceRef& a, const CellFaceRef& b) { return a.key < b.key; }))
      errors.add("face of boundary group \"", raw.groups[g].name, "\" at node ", as_point(node_at(raw.nodes, key[0])),
                 " is not on the boundary of the volume mesh");
  errors.throw_if_any("invalid boundary");

  // 5. Faces: interior sorted by (owner, neighbour), then boundary faces by group, then owner.
  struct FaceRec {
    std::uint32_t group;  // no_group for interior
    CellIdx owner, neighbour;
    CellIdx raw_owner;
    std::uint8_t local;
  };
  std::vector<FaceRec> recs;
  recs.reserve(pairs.size() + open.size());
  for (const Pair& p : pairs) {
    const bool a_owns = new_of_old[p.a.cell] < new_of_old[p.b.cell];
    const CellFaceRef& own = a_owns ? p.a : p.b;
    const CellFaceRef& nb = a_owns ? p.b : p.a;
    recs.push_back({no_group, new_of_old[own.cell], new_of_old[nb.cell], own.cell, own.local});
  }
  for (std::size_t i = 0; i < open.size(); ++i)
    recs.push_back({open_group[i], new_of_old[open[i].cell], 0, open[i].cell, open[i].local});
  std::sort(recs.begin(), recs.end(), [](const FaceRec& a, const FaceRec& b) {
    const std::uint32_t ga = a.group == no_group ? 0 : a.group + 1, gb = b.group == no_group ? 0 : b.group + 1;
    return std::tie(ga, a.owner, a.neighbour) < std::tie(gb, b.owner, b.neighbour);
  });

  FaceSoA& F = mesh.faces;
  const std::size_t nf = recs.size();
  F.owner.resize(nf);
  F.nx.resize(nf), F.ny.resize(nf), F.nz.resize(nf), F.area.resize(nf);
  F.cx.resize(nf), F.cy.resize(nf), F.cz.resize(nf);
  F.node_offset.assign(nf + 1, 0);
  F.n_interior = static_cast<FaceIdx>(pairs.size());
  F.n_inner = F.n_interior;
  F.neighbour.resize(F.n_interior);
  std::vector<Vec3> closure(n_cells);
  std::vector<double> abs_area(n_cells, 0.0);
  for (std::size_t f = 0; f < nf; ++f) {
    const FaceRec& r = recs[f];
    const RawCell& c = raw.cells[r.raw_owner];
    const LocalFace& lf = local_faces(c.shape)[r.local];
    for (int k = 0; k < lf.n_nodes; ++k) F.nodes.push_back(c.nodes[lf.node[k]]);
    F.node_offset[f + 1] = static_cast<std::uint32_t>(F.nodes.size());
    const auto g = polygon_geometry(lf.n_nodes, [&](int k) { return node_at(raw.nodes, c.nodes[lf.node[k]]); });
    const double a = norm(g.area_vector);
    F.owner[f] = r.owner;
    if (f < F.n_interior) F.neighbour[f] = r.neighbour;
    F.area[f] = a;
    F.nx[f] = g.area_vector.x / a, F.ny[f] = g.area_vector.y / a, F.nz[f] = g.area_vector.z / a;
    F.cx[f] = g.centroid.x, F.cy[f] = g.centroid.y, F.cz[f] = g.centroid.z;
    closure[r.owner] += g.area_vector;
    abs_area[r.owner] += a;
    if (f < F.n_interior) closure[r.neighbour] -= g.area_vector, abs_area[r.neighbour] += a;
  }
  for (std::uint32_t g = 0, f = F.n_interior; g < raw.groups.size(); ++g) {
    const FaceIdx begin = f;
    while (f < nf && recs[f].group == g) ++f;
    if (f > begin) mesh.patches.push_back({raw.groups[g].name, group_kind[g], begin, f});
  }

  // 6. Closed cells: the outward area vectors must sum to zero (to round-off).
  constexpr double closure_tol = 1e-10;
  for (CellIdx c = 0; c < n_cells; ++c)
    if (norm(closure[c]) > closure_tol * abs_area[c])
      errors.add("open cell: element ", mesh.cells.gmsh_tag[c], " at ",
                 as_point({mesh.cells.cx[c], mesh.cells.cy[c], mesh.cells.cz[c]}), ", |sum S_f| = ", norm(closure[c]));
  errors.throw_if_any("open cells");
  mesh.fingerprint = mesh_fingerprint(mesh);
  return mesh;
}

}  // namespace flightsim::solver
