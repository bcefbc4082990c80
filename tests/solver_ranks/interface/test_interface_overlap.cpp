// SPDX-License-Identifier: MIT
// Overlap areas of a sliding interface: the two sides of one cylinder (side and caps), meshed
// independently by Gmsh at different sizes, the inner one turned. Properties: the weights of
// every face sum to one, the cylinder side is tiled exactly, the caps' rim sliver is small,
// the binned search finds what all pairs find, a full turn changes nothing, identical meshes
// overlap face by face, and faces off the surface are refused by name.
#include "interface/interface_overlap.hpp"
#include "interface/polygon_clip.hpp"

#include <gmsh.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <numbers>
#include <random>
#include <string>
#include <unordered_map>

namespace fs = flightsim::solver;

namespace {

constexpr double pi = std::numbers::pi;
constexpr double radius = 1.0, length = 1.2;

// A tilted axis away from the origin, so that no coordinate is special.
fs::RevolutionSurface test_surface() {
  const flightsim::Vec3 a{0.2, 0.3, 0.93};
  return {{0.3, -0.2, 0.5}, (1.0 / flightsim::norm(a)) * a, radius, 0.0, length};
}

// The whole cylinder surface (side and both caps) meshed by Gmsh with triangles of size h.
fs::InterfaceFaces gmsh_cylinder(double h) {
  static std::map<double, fs::InterfaceFaces> cache;
  if (const auto it = cache.find(h); it != cache.end()) return it->second;
  const fs::RevolutionSurface s = test_surface();
  gmsh::initialize(0, nullptr, false);
  gmsh::option::setNumber("General.Terminal", 0);
  gmsh::option::setNumber("General.NumThreads", 1);
  gmsh::model::add("cylinder");
  const flightsim::Vec3 d = length * s.axis;
  gmsh::model::occ::addCylinder(s.origin.x, s.origin.y, s.origin.z, d.x, d.y, d.z, radius);
  gmsh::model::occ::synchronize();
  gmsh::option::setNumber("Mesh.MeshSizeMax", h);
  gmsh::model::mesh::generate(2);
  std::vector<std::size_t> tags;
  std::vector<double> xyz, param;
  gmsh::model::mesh::getNodes(tags, xyz, param, -1, -1, false, false);
  fs::InterfaceFaces out;
  std::unordered_map<std::size_t, std::uint32_t> index;
  for (std::size_t k = 0; k < tags.size(); ++k) {
    index[tags[k]] = static_cast<std::uint32_t>(out.nodes.size());
    out.nodes.push_back({xyz[3 * k], xyz[3 * k + 1], xyz[3 * k + 2]});
  }
  std::vector<int> types;
  std::vector<std::vector<std::size_t>> element_tags, element_nodes;
  gmsh::model::mesh::getElements(types, element_tags, element_nodes, 2, -1);
  out.offset.push_back(0);
  for (std::size_t t = 0; t < types.size(); ++t) {
    const std::size_t per = types[t] == 2 ? 3 : types[t] == 3 ? 4 : 0;  // 3-node triangle, 4-node quad
    EXPECT_NE(per, 0u) << "unexpected Gmsh element type " << types[t];
    if (per == 0) continue;
    for (std::size_t e = 0; e < element_nodes[t].size() / per; ++e) {
      for (std::size_t k = 0; k < per; ++k) out.face_nodes.push_back(index.at(element_nodes[t][per * e + k]));
      out.offset.push_back(static_cast<std::uint32_t>(out.face_nodes.size()));
    }
  }
  gmsh::finalize();
  return cache[h] = out;
}

// The same faces wound the other way: the outer side's normals point the other way.
fs::InterfaceFaces reversed(fs::InterfaceFaces f) {
  for (std::size_t i = 0; i + 1 < f.offset.size(); ++i)
    std::reverse(f.face_nodes.begin() + f.offset[i], f.face_nodes.begin() + f.offset[i + 1]);
  return f;
}

// The cylinder side alone as an n_theta x n_s grid of quads; interior nodes jittered along the
// surface (s always, theta when theta_jitter), rim nodes only in theta and by +-rim_noise off
// the cap planes (a mesh file's last digits). Jitter 0.2 of a cell keeps every quad convex in
// (R theta, s).
fs::InterfaceFaces structured_side(int n_theta, int n_s, bool theta_jitter, unsigned seed, double rim_noise = 0.0) {
  const fs::RevolutionSurface s = test_surface();
  const flightsim::Vec3 helper{1, 0, 0};
  const flightsim::Vec3 w = helper - flightsim::dot(helper, s.axis) * s.axis;
  const flightsim::Vec3 b1 = (1.0 / flightsim::norm(w)) * w, b2 = flightsim::cross(s.axis, b1);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> jitter(-0.2, 0.2);
  std::vector<double> row_jitter(static_cast<std::size_t>(n_s) + 1);
  for (auto& j : row_jitter) j = jitter(rng);
  fs::InterfaceFaces out;
  for (int m = 0; m <= n_s; ++m) {
    for (int k = 0; k < n_theta; ++k) {
      const double theta = 2.0 * pi * (k + (theta_jitter ? jitter(rng) : 0.0)) / n_theta;
      const bool rim = m == 0 || m == n_s;
      const double dm = rim ? 0.0 : row_jitter[static_cast<std::size_t>(m)];
      const double along = s.s_min + (s.s_max - s.s_min) * (m + dm) / n_s + (rim ? rim_noise * jitter(rng) / 0.2 : 0.0);
      out.nodes.push_back(s.origin + radius * (std::cos(theta) * b1 + std::sin(theta) * b2) + along * s.axis);
    }
  }
  auto node = [n_theta](int k, int m) { return static_cast<std::uint32_t>(m * n_theta + (k % n_theta)); };
  out.offset.push_back(0);
  for (int m = 0; m < n_s; ++m) {
    for (int k = 0; k < n_theta; ++k) {
      for (const std::uint32_t v : {node(k, m), node(k + 1, m), node(k + 1, m + 1), node(k, m + 1)})
        out.face_nodes.push_back(v);
      out.offset.push_back(static_cast<std::uint32_t>(out.face_nodes.size()));
    }
  }
  return out;
}

double max_node_radius(const fs::InterfaceFaces& f, std::size_t face) {
  const fs::RevolutionSurface s = test_surface();
  double r = 0.0;
  for (std::uint32_t k = f.offset[face]; k < f.offset[face + 1]; ++k) {
    const flightsim::Vec3 d = f.nodes[f.face_nodes[k]] - s.origin;
    r = std::max(r, flightsim::norm(d - flightsim::dot(d, s.axis) * s.axis));
  }
  return r;
}

struct Figures {
  double weight_sum_dev = 0.0;      // max |sum_j w_ij - 1| over faces of both sides
  double side_cover_dev = 0.0;      // max |sum_j S_ij / S_i - 1| over side faces of both sides
  double side_total_dev = 0.0;      // |sum of side pieces / (2 pi R L) - 1|
  double cap_sliver = 0.0;          // max uncovered fraction of a cap face
  double cap_sliver_total = 0.0;    // uncovered cap area / cap area
  double cap_inner_dev = 0.0;       // max |uncovered| of cap faces away from the rim
  double cap_overcover = 0.0;       // max of -uncovered on caps (pieces exceeding their face)
  std::size_t uncovered_faces = 0;  // faces without any piece
  std::size_t part_mismatch = 0;    // pieces joining different parts
};

Figures figures(const fs::InterfaceOverlap& ov, const fs::InterfaceFaces& inner_faces,
                const fs::InterfaceFaces& outer_faces) {
  Figures fig;
  const std::vector<double> w_in = fs::weights_inner(ov), w_out = fs::weights_outer(ov);
  std::vector<double> sum_in(ov.inner_param_area.size(), 0.0), sum_out(ov.outer_param_area.size(), 0.0);
  double side_total = 0.0;
  for (std::size_t p = 0; p < ov.pieces.size(); ++p) {
    const fs::OverlapPiece& piece = ov.pieces[p];
    sum_in[piece.inner] += w_in[p];
    sum_out[piece.outer] += w_out[p];
    if (ov.inner_part[piece.inner] != ov.outer_part[piece.outer]) ++fig.part_mismatch;
    if (ov.inner_part[piece.inner] == fs::SurfacePart::side) side_total += piece.area;
  }
  double cap_area = 0.0, cap_uncovered = 0.0;
  auto side_of = [&](const std::vector<double>& sums, const std::vector<double>& uncovered,
                     const std::vector<double>& area, const std::vector<fs::SurfacePart>& part,
                     const fs::InterfaceFaces& faces) {
    for (std::size_t f = 0; f < sums.size(); ++f) {
      if (sums[f] == 0.0) ++fig.uncovered_faces;
      fig.weight_sum_dev = std::max(fig.weight_sum_dev, std::abs(sums[f] - 1.0));
      if (part[f] == fs::SurfacePart::side) {
        fig.side_cover_dev = std::max(fig.side_cover_dev, std::abs(uncovered[f]));
        continue;
      }
      fig.cap_sliver = std::max(fig.cap_sliver, uncovered[f]);
      fig.cap_overcover = std::max(fig.cap_overcover, -uncovered[f]);
      cap_area += area[f];
      cap_uncovered += uncovered[f] * area[f];
      // Both sides' rim chords lie within h^2 / (8 R) of the circle (< 0.002 R here): a face
      // whose nodes stay 0.01 R inside it is covered exactly.
      if (max_node_radius(faces, f) < radius - 0.01)
        fig.cap_inner_dev = std::max(fig.cap_inner_dev, std::abs(uncovered[f]));
    }
  };
  side_of(sum_in, ov.inner_uncovered, ov.inner_param_area, ov.inner_part, inner_faces);
  side_of(sum_out, ov.outer_uncovered, ov.outer_param_area, ov.outer_part, outer_faces);
  fig.cap_sliver_total = cap_area > 0.0 ? cap_uncovered / cap_area : 0.0;
  fig.side_total_dev = std::abs(side_total / (2.0 * pi * radius * length) - 1.0);
  return fig;
}

std::vector<double> test_angles() {
  std::mt19937 rng(20240611);
  std::uniform_real_distribution<double> angle(-2.0 * pi, 4.0 * pi);
  std::vector<double> phi{0.0, 2.0 * pi};
  for (int k = 0; k < 20; ++k) phi.push_back(angle(rng));
  return phi;
}

// Same pairs in the same order, areas equal to `rel` of the inner face's area.
void expect_same_pieces(const fs::InterfaceOverlap& a, const fs::InterfaceOverlap& b, double rel,
                        const std::string& what) {
  ASSERT_EQ(a.pieces.size(), b.pieces.size()) << what;
  for (std::size_t p = 0; p < a.pieces.size(); ++p) {
    const fs::OverlapPiece &x = a.pieces[p], &y = b.pieces[p];
    ASSERT_EQ(x.inner, y.inner) << what << ", piece " << p;
    ASSERT_EQ(x.outer, y.outer) << what << ", piece " << p;
    ASSERT_LE(std::abs(x.area - y.area), rel * a.inner_param_area[x.inner]) << what << ", piece " << p;
  }
  for (std::size_t i = 0; i < a.inner_uncovered.size(); ++i)
    ASSERT_NEAR(a.inner_uncovered[i], b.inner_uncovered[i], 10 * rel) << what << ", inner face " << i;
  for (std::size_t j = 0; j < a.outer_uncovered.size(); ++j)
    ASSERT_NEAR(a.outer_uncovered[j], b.outer_uncovered[j], 10 * rel) << what << ", outer face " << j;
}

}  // namespace

TEST(PolygonClip, AreasOfLiteralPolygons) {
  using fs::Point2;
  auto poly = [](std::initializer_list<Point2> pts) {
    fs::Polygon2 p;
    for (const Point2& q : pts) p.p[p.n++] = q;
    return p;
  };
  const fs::Polygon2 square = poly({{0, 0}, {1, 0}, {1, 1}, {0, 1}});
  auto clipped = [&](const fs::Polygon2& subject, const fs::Polygon2& clip) {
    return fs::signed_area(fs::clip_convex(subject, clip.p.data(), clip.n));
  };
  EXPECT_DOUBLE_EQ(fs::signed_area(square), 1.0);
  EXPECT_DOUBLE_EQ(fs::signed_area(poly({{0, 0}, {0, 1}, {1, 1}, {1, 0}})), -1.0);
  EXPECT_DOUBLE_EQ(clipped(square, square), 1.0);
  EXPECT_DOUBLE_EQ(clipped(square, poly({{0.5, 0.5}, {1.5, 0.5}, {1.5, 1.5}, {0.5, 1.5}})), 0.25);
  EXPECT_DOUBLE_EQ(clipped(square, poly({{0.5, 0}, {1, 0.5}, {0.5, 1}, {0, 0.5}})), 0.5);  // diamond inside
  EXPECT_DOUBLE_EQ(clipped(poly({{0.5, 0}, {1, 0.5}, {0.5, 1}, {0, 0.5}}), square), 0.5);
  EXPECT_DOUBLE_EQ(clipped(square, poly({{0, 0}, {2, 0}, {0, 2}})), 1.0);      // square inside, corner on edge
  EXPECT_DOUBLE_EQ(clipped(poly({{0, 0}, {2, 0}, {0, 2}}), square), 1.0);
  EXPECT_DOUBLE_EQ(clipped(square, poly({{1, 0}, {2, 0}, {2, 1}, {1, 1}})), 0.0);  // shares an edge
  EXPECT_DOUBLE_EQ(clipped(square, poly({{3, 3}, {4, 3}, {4, 4}})), 0.0);          // apart
  // Triangle (0,0) (1,0) (0,1) against the half plane x >= 0.5 of the square: area 1/8.
  EXPECT_DOUBLE_EQ(clipped(poly({{0, 0}, {1, 0}, {0, 1}}), poly({{0.5, 0}, {1, 0}, {1, 1}, {0.5, 1}})), 0.125);
}

TEST(InterfaceOverlap, WeightsSumToOneSideTiledExactlyCapSliverSmall) {
  const fs::RevolutionSurface surface = test_surface();
  const fs::InterfaceFaces inner_faces = gmsh_cylinder(0.08 * radius);
  const fs::InterfaceFaces outer_faces = reversed(gmsh_cylinder(0.11 * radius));
  const fs::InterfaceSide inner(surface, inner_faces, 1e-6, "inner");
  const fs::InterfaceSide outer(surface, outer_faces, 1e-6, "outer");
  std::printf("[ figures  ] faces: inner %zu (side %zu), outer %zu (side %zu)\n", inner.face_count(),
              inner.faces_on(fs::SurfacePart::side).size(), outer.face_count(),
              outer.faces_on(fs::SurfacePart::side).size());
  ASSERT_GT(inner.faces_on(fs::SurfacePart::cap_min).size(), 0u);
  ASSERT_GT(outer.faces_on(fs::SurfacePart::cap_max).size(), 0u);

  Figures worst;
  for (const double phi : test_angles()) {
    const Figures f = figures(fs::compute_overlap(inner, outer, phi), inner_faces, outer_faces);
    EXPECT_EQ(f.uncovered_faces, 0u) << "phi = " << phi;
    EXPECT_EQ(f.part_mismatch, 0u) << "phi = " << phi;
    // Round-off only: a few clipped pieces per face, each exact to a few ulps.
    EXPECT_LE(f.weight_sum_dev, 1e-12) << "phi = " << phi;
    EXPECT_LE(f.side_cover_dev, 1e-12) << "phi = " << phi;
    EXPECT_LE(f.side_total_dev, 1e-12) << "phi = " << phi;
    EXPECT_LE(f.cap_inner_dev, 1e-12) << "phi = " << phi;
    EXPECT_LE(f.cap_overcover, 1e-12) << "phi = " << phi;
    // Rim sliver: the other side's chords leave a gap up to h^2 / (8 R) deep along a rim edge,
    // O(h / R) of a rim face (3.3 % measured at 0.08 / 0.11 R).
    EXPECT_LT(f.cap_sliver, 0.05) << "phi = " << phi;
    EXPECT_GT(f.cap_sliver, 0.0) << "phi = " << phi << ": independent rims must leave a sliver";
    worst.weight_sum_dev = std::max(worst.weight_sum_dev, f.weight_sum_dev);
    worst.side_cover_dev = std::max(worst.side_cover_dev, f.side_cover_dev);
    worst.side_total_dev = std::max(worst.side_total_dev, f.side_total_dev);
    worst.cap_inner_dev = std::max(worst.cap_inner_dev, f.cap_inner_dev);
    worst.cap_sliver = std::max(worst.cap_sliver, f.cap_sliver);
    worst.cap_sliver_total = std::max(worst.cap_sliver_total, f.cap_sliver_total);
  }
  std::printf("[ figures  ] 22 angles, max |sum w - 1| %.2e, side max |sum S_ij/S_i - 1| %.2e, "
              "side total rel dev %.2e\n",
              worst.weight_sum_dev, worst.side_cover_dev, worst.side_total_dev);
  std::printf("[ figures  ] caps: max rim-face sliver %.4f, uncovered cap area / cap area %.2e, away from rim %.2e\n",
              worst.cap_sliver, worst.cap_sliver_total, worst.cap_inner_dev);
}

TEST(InterfaceOverlap, QuadSideAgainstTriangleSideTilesExactly) {
  const fs::RevolutionSurface surface = test_surface();
  const fs::InterfaceFaces inner_faces = gmsh_cylinder(0.09 * radius);
  // Rim nodes 3e-8 R off the cap planes, well inside the tolerance: snapped onto them, or the
  // two sides' rectangles would differ by that much.
  const fs::InterfaceFaces outer_faces = structured_side(70, 13, true, 7, 3e-8 * radius);
  const fs::InterfaceSide inner(surface, inner_faces, 1e-6, "inner");
  const fs::InterfaceSide outer(surface, outer_faces, 1e-6, "outer");
  ASSERT_EQ(outer.faces_on(fs::SurfacePart::side).size(), outer.face_count());
  double worst = 0.0;
  for (const double phi : test_angles()) {
    const fs::InterfaceOverlap ov = fs::compute_overlap(inner, outer, phi);
    for (std::size_t i = 0; i < inner.face_count(); ++i)
      if (inner.part(i) == fs::SurfacePart::side) worst = std::max(worst, std::abs(ov.inner_uncovered[i]));
    for (std::size_t j = 0; j < outer.face_count(); ++j) worst = std::max(worst, std::abs(ov.outer_uncovered[j]));
  }
  std::printf("[ figures  ] quads vs triangles: side max |sum S_ij/S_i - 1| %.2e\n", worst);
  EXPECT_LE(worst, 1e-12);
}

TEST(InterfaceOverlap, BinnedSearchEqualsAllPairs) {
  const fs::RevolutionSurface surface = test_surface();
  const fs::InterfaceSide inner(surface, gmsh_cylinder(0.3 * radius), 1e-6, "inner");
  const fs::InterfaceSide outer(surface, reversed(gmsh_cylinder(0.4 * radius)), 1e-6, "outer");
  const fs::InterfaceSide quads(surface, structured_side(17, 4, true, 3), 1e-6, "quads");
  std::size_t pieces = 0;
  for (const double phi : test_angles()) {
    const fs::InterfaceOverlap binned = fs::compute_overlap(inner, outer, phi);
    expect_same_pieces(binned, fs::compute_overlap(inner, outer, phi, fs::OverlapSearch::all_pairs), 1e-14,
                       "triangles, phi = " + std::to_string(phi));
    expect_same_pieces(fs::compute_overlap(quads, outer, phi),
                       fs::compute_overlap(quads, outer, phi, fs::OverlapSearch::all_pairs), 1e-14,
                       "quads, phi = " + std::to_string(phi));
    pieces += binned.pieces.size();
  }
  EXPECT_GT(pieces, 0u);
}

TEST(InterfaceOverlap, FullTurnGivesTheSamePieces) {
  const fs::RevolutionSurface surface = test_surface();
  const fs::InterfaceSide inner(surface, gmsh_cylinder(0.2 * radius), 1e-6, "inner");
  const fs::InterfaceSide outer(surface, reversed(gmsh_cylinder(0.25 * radius)), 1e-6, "outer");
  for (const double phi : {0.0, 0.3, 1.7, -2.9, 5.5}) {
    const fs::InterfaceOverlap a = fs::compute_overlap(inner, outer, phi);
    // The angle itself is rounded when 2 pi is added: areas agree to that, not bitwise.
    expect_same_pieces(a, fs::compute_overlap(inner, outer, phi + 2.0 * pi), 1e-12, "phi + 2 pi");
    expect_same_pieces(a, fs::compute_overlap(inner, outer, phi - 4.0 * pi), 1e-12, "phi - 4 pi");
  }
}

// The conservative closure projects each component's mismatch out (sliding_interface.cpp): a
// face without pieces and a cluster apart from the rest are components of their own.
TEST(InterfaceOverlap, ComponentsOfTheOverlapGraph) {
  fs::InterfaceOverlap ov;
  ov.inner_param_area.assign(4, 1.0);
  ov.outer_param_area.assign(3, 1.0);
  ov.pieces = {{0, 0, 0.5}, {1, 0, 0.5}, {1, 1, 0.5}, {3, 2, 1.0}};
  EXPECT_EQ(fs::overlap_components(ov), (std::vector<std::uint32_t>{0, 0, 1, 2, 0, 0, 2}));

  const fs::RevolutionSurface surface = test_surface();
  const fs::InterfaceSide inner(surface, gmsh_cylinder(0.15 * radius), 1e-6, "inner");
  const fs::InterfaceSide outer(surface, reversed(gmsh_cylinder(0.11 * radius)), 1e-6, "outer");
  const fs::InterfaceOverlap real = fs::compute_overlap(inner, outer, 0.7);
  const std::vector<std::uint32_t> id = fs::overlap_components(real);
  ASSERT_EQ(id.size(), inner.face_count() + outer.face_count());
  for (const fs::OverlapPiece& piece : real.pieces) EXPECT_EQ(id[piece.inner], id[inner.face_count() + piece.outer]);
  const std::uint32_t components = *std::max_element(id.begin(), id.end()) + 1;
  EXPECT_GE(components, 3u);  // side and two caps never join
  EXPECT_LE(components, 3u + static_cast<std::uint32_t>(id.size() / 100));
}

TEST(InterfaceOverlap, IdenticalMeshesOverlapFaceByFace) {
  const fs::RevolutionSurface surface = test_surface();
  const fs::InterfaceFaces faces = gmsh_cylinder(0.15 * radius);
  const fs::InterfaceSide inner(surface, faces, 1e-6, "inner");
  const fs::InterfaceSide outer(surface, reversed(faces), 1e-6, "outer");
  const fs::InterfaceOverlap ov = fs::compute_overlap(inner, outer, 0.0);
  ASSERT_EQ(ov.pieces.size(), inner.face_count());
  for (std::size_t p = 0; p < ov.pieces.size(); ++p) {
    EXPECT_EQ(ov.pieces[p].inner, p);
    EXPECT_EQ(ov.pieces[p].outer, p);
    EXPECT_NEAR(ov.pieces[p].area / ov.inner_param_area[p], 1.0, 1e-14);
  }
}

// Columns of equal width: turning by whole columns maps each face onto another one.
TEST(InterfaceOverlap, TurnByWholeColumnsMapsFacesOntoFaces) {
  constexpr int n_theta = 24, n_s = 5, columns = 7;
  const fs::RevolutionSurface surface = test_surface();
  const fs::InterfaceFaces faces = structured_side(n_theta, n_s, false, 11);
  const fs::InterfaceSide inner(surface, faces, 1e-6, "inner");
  const fs::InterfaceSide outer(surface, reversed(faces), 1e-6, "outer");
  for (const int turn : {columns, -columns, n_theta + columns}) {
    const fs::InterfaceOverlap ov = fs::compute_overlap(inner, outer, 2.0 * pi * turn / n_theta);
    const std::vector<double> w = fs::weights_inner(ov);
    std::vector<double> largest(inner.face_count(), 0.0);
    std::vector<std::uint32_t> target(inner.face_count(), 0);
    for (std::size_t p = 0; p < ov.pieces.size(); ++p) {
      if (w[p] <= largest[ov.pieces[p].inner]) continue;
      largest[ov.pieces[p].inner] = w[p];
      target[ov.pieces[p].inner] = ov.pieces[p].outer;
    }
    for (std::uint32_t i = 0; i < inner.face_count(); ++i) {
      const int k = static_cast<int>(i) % n_theta, m = static_cast<int>(i) / n_theta;
      const auto expected = static_cast<std::uint32_t>(m * n_theta + ((k + turn) % n_theta + n_theta) % n_theta);
      EXPECT_EQ(target[i], expected) << "face " << i << ", turn " << turn;
      EXPECT_GT(largest[i], 1.0 - 1e-12) << "face " << i << ", turn " << turn;
    }
  }
}

// The sign convention: phi turns the inner side right-handed about the axis. Each inner face's
// partners, weighted, sit where the face's centre goes under that rotation (to within a face).
TEST(InterfaceOverlap, TurnIsRightHandedAboutTheAxis) {
  const fs::RevolutionSurface surface = test_surface();
  const fs::InterfaceFaces inner_faces = gmsh_cylinder(0.15 * radius);
  const fs::InterfaceFaces outer_faces = reversed(gmsh_cylinder(0.2 * radius));
  const fs::InterfaceSide inner(surface, inner_faces, 1e-6, "inner");
  const fs::InterfaceSide outer(surface, outer_faces, 1e-6, "outer");
  auto centre = [](const fs::InterfaceFaces& f, std::size_t face) {
    flightsim::Vec3 c;
    for (std::uint32_t k = f.offset[face]; k < f.offset[face + 1]; ++k) c += f.nodes[f.face_nodes[k]];
    return (1.0 / (f.offset[face + 1] - f.offset[face])) * c;
  };
  for (const double phi : {0.5, -1.2, 2.5}) {
    const fs::InterfaceOverlap ov = fs::compute_overlap(inner, outer, phi);
    const std::vector<double> w = fs::weights_inner(ov);
    std::vector<flightsim::Vec3> partners(inner.face_count());
    for (std::size_t p = 0; p < ov.pieces.size(); ++p)
      partners[ov.pieces[p].inner] += w[p] * centre(outer_faces, ov.pieces[p].outer);
    double worst = 0.0;
    const flightsim::Vec3& a = surface.axis;
    for (std::size_t i = 0; i < inner.face_count(); ++i) {
      const flightsim::Vec3 d = centre(inner_faces, i) - surface.origin;  // Rodrigues' rotation by phi about a
      const flightsim::Vec3 turned =
          std::cos(phi) * d + std::sin(phi) * flightsim::cross(a, d) + (1.0 - std::cos(phi)) * flightsim::dot(a, d) * a;
      worst = std::max(worst, flightsim::norm(surface.origin + turned - partners[i]));
    }
    std::printf("[ figures  ] phi = %.1f: largest distance from a turned face centre to its partners' %.3f R\n", phi,
                worst / radius);
    // Faces are 0.15 to 0.2 R across; the opposite turn would be off by up to 2 R sin|phi|.
    EXPECT_LT(worst, 0.15 * radius) << "phi = " << phi;
  }
}

TEST(InterfaceSide, FaceOffTheSurfaceThrowsNamingIt) {
  const fs::RevolutionSurface surface = test_surface();
  const fs::InterfaceFaces good = gmsh_cylinder(0.3 * radius);
  EXPECT_NO_THROW(fs::InterfaceSide(surface, good, 1e-6, "outer"));

  // One node of the side 3 % of the radius out, one of a cap 3 % along the axis.
  for (const bool on_cap : {false, true}) {
    fs::InterfaceFaces bad = good;
    std::uint32_t node = 0;
    for (; node < bad.nodes.size(); ++node) {
      const flightsim::Vec3 d = bad.nodes[node] - surface.origin;
      const double s = flightsim::dot(d, surface.axis), r = flightsim::norm(d - s * surface.axis);
      if (on_cap ? std::abs(s) < 1e-9 && r < 0.7 * radius : std::abs(r - radius) < 1e-9 && s > 0.3 && s < 0.9) break;
    }
    ASSERT_LT(node, bad.nodes.size());
    const flightsim::Vec3 d = bad.nodes[node] - surface.origin;
    const flightsim::Vec3 radial = d - flightsim::dot(d, surface.axis) * surface.axis;
    bad.nodes[node] += on_cap ? 0.03 * radius * surface.axis : (0.03 / flightsim::norm(radial)) * radial;
    std::size_t face = 0;
    while (std::find(bad.face_nodes.begin() + bad.offset[face], bad.face_nodes.begin() + bad.offset[face + 1],
                     node) == bad.face_nodes.begin() + bad.offset[face + 1])
      ++face;
    try {
      fs::InterfaceSide side(surface, bad, 1e-6, "outer");
      ADD_FAILURE() << "a node 3 % off the " << (on_cap ? "cap" : "cylinder") << " was accepted";
    } catch (const fs::InterfaceError& e) {
      const std::string what = e.what();
      std::printf("[ message  ] %s\n", what.c_str());
      EXPECT_NE(what.find("outer face " + std::to_string(face) + ":"), std::string::npos) << what;
      EXPECT_NE(what.find("lies on no part"), std::string::npos) << what;
    }
  }
}

TEST(InterfaceSide, MalformedFacesThrow) {
  const fs::RevolutionSurface surface = test_surface();
  const fs::InterfaceFaces good = structured_side(12, 3, false, 1);
  auto throws_with = [&](const fs::InterfaceFaces& f, const std::string& needle) {
    try {
      fs::InterfaceSide side(surface, f, 1e-6, "inner");
      ADD_FAILURE() << "accepted, expected an error with \"" << needle << "\"";
    } catch (const fs::InterfaceError& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
  };
  fs::InterfaceFaces f = good;
  f.offset.back() -= 1;
  throws_with(f, "offsets expected");
  f = good;
  f.offset[3] = f.offset[2] + 5;
  throws_with(f, "inner face 2: 3 or 4 nodes expected, got 5");
  f = good;
  f.offset[f.offset.size() - 2] = static_cast<std::uint32_t>(f.face_nodes.size() + 1);  // past the end
  throws_with(f, "offsets out of order");
  f = good;
  f.face_nodes[9] = static_cast<std::uint32_t>(f.nodes.size());
  throws_with(f, "inner face 2: node index");
  f = good;
  std::swap(f.face_nodes[4 * 5 + 1], f.face_nodes[4 * 5 + 2]);  // a bow tie
  throws_with(f, "inner face 5:");
  f = good;
  f.face_nodes[4 * 6 + 1] = f.face_nodes[4 * 6];  // repeated node: a triangle counted as a quad
  f.face_nodes[4 * 6 + 2] = f.face_nodes[4 * 6];
  throws_with(f, "inner face 6: degenerate");

  fs::RevolutionSurface other = surface;
  other.radius *= 1.001;
  const fs::InterfaceSide a(surface, good, 1e-6, "inner");
  fs::InterfaceFaces scaled = good;
  for (flightsim::Vec3& x : scaled.nodes) {
    const flightsim::Vec3 d = x - surface.origin;
    const double s = flightsim::dot(d, surface.axis);
    x = surface.origin + s * surface.axis + 1.001 * (d - s * surface.axis);
  }
  const fs::InterfaceSide b(other, scaled, 1e-6, "outer");
  EXPECT_THROW((void)fs::compute_overlap(a, b, 0.0), fs::InterfaceError);
}

TEST(InterfaceOverlap, TimingForTwoTimesFiveThousandFaces) {
  const fs::RevolutionSurface surface = test_surface();
  const fs::InterfaceFaces inner_faces = gmsh_cylinder(0.076 * radius);
  const fs::InterfaceFaces outer_faces = reversed(gmsh_cylinder(0.072 * radius));
  const auto t0 = std::chrono::steady_clock::now();
  const fs::InterfaceSide inner(surface, inner_faces, 1e-6, "inner");
  const fs::InterfaceSide outer(surface, outer_faces, 1e-6, "outer");
  const auto t1 = std::chrono::steady_clock::now();
  // Best and median of 7 batches of 10 calls: the machine is shared, the best is the kernel's.
  constexpr int batches = 7, calls = 10;
  std::vector<double> per_call;
  std::size_t pieces = 0;
  for (int b = 0; b < batches; ++b) {
    const auto start = std::chrono::steady_clock::now();
    for (int k = 0; k < calls; ++k)
      pieces = fs::compute_overlap(inner, outer, 0.1 + 0.37 * (b * calls + k)).pieces.size();
    per_call.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count() /
                       calls);
  }
  std::sort(per_call.begin(), per_call.end());
  std::printf("[ figures  ] %zu inner x %zu outer faces: both sides built in %.2f ms; compute_overlap per call "
              "best %.2f ms, median %.2f ms (%zu pieces)\n",
              inner.face_count(), outer.face_count(), std::chrono::duration<double, std::milli>(t1 - t0).count(),
              per_call.front(), per_call[batches / 2], pieces);
  EXPECT_GT(pieces, 0u);
}
