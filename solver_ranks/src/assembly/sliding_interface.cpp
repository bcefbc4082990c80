// SPDX-License-Identifier: MIT
#include "assembly/sliding_interface.hpp"

#include "mesh_naming/naming.hpp"

#include "mesh/raw_mesh.hpp"
#include "numerics/muscl.hpp"
#include "numerics/roe_flux.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <numbers>
#include <numeric>

namespace flightsim::solver {

namespace {

constexpr std::uint32_t not_here = 0xffffffffu;  // as SlidingInterfaces::not_here

// "interface_<R>_inner" -> (R, true); "interface_<R>_outer" -> (R, false) (mesh_naming).
bool split_name(const std::string& patch, std::string& rotor, bool& inner) {
  const mesh_naming::GroupName g = mesh_naming::parse_surface_group(patch);
  if (g.role != mesh_naming::GroupRole::interface_inner && g.role != mesh_naming::GroupRole::interface_outer) return false;
  rotor = g.rotor;
  inner = g.role == mesh_naming::GroupRole::interface_inner;
  return true;
}

// The zone of a patch's cells over all ranks; throws if it has no face or several zones.
ZoneIdx zone_of_patch(const Mesh& mesh, const Patch& p, Exchange* ex) {
  constexpr double none = 1e9;
  double z[2] = {none, none};  // smallest zone, minus the largest
  for (FaceIdx f = p.begin; f < p.end; ++f) {
    const double zf = mesh.cells.zone[mesh.faces.owner[f]];
    z[0] = std::min(z[0], zf), z[1] = std::min(z[1], -zf);
  }
  if (ex) ex->min(z);
  if (z[0] == none) throw MeshError("interface patch \"" + p.name + "\" has no faces");
  if (z[0] != -z[1])
    throw MeshError("interface patch \"" + p.name + "\" borders zones \"" + mesh.zones[static_cast<ZoneIdx>(z[0])] +
                    "\" and \"" + mesh.zones[static_cast<ZoneIdx>(-z[1])] + "\" (one side must lie in one zone)");
  return static_cast<ZoneIdx>(z[0]);
}

// Every rank's rows (width doubles each) in rank order, on every rank: each rank writes its
// rows at its offset into zeros and the ranks sum them (x + 0 = x exactly). Collective.
std::vector<double> gather_rows(Exchange* ex, const std::vector<double>& mine, std::size_t width,
                                std::size_t& my_first) {
  my_first = 0;
  if (!ex) return mine;
  std::vector<double> counts(static_cast<std::size_t>(ex->size()), 0.0);
  counts[static_cast<std::size_t>(ex->rank())] = static_cast<double>(mine.size() / width);
  ex->sum(counts);
  std::size_t total = 0;
  for (int r = 0; r < ex->size(); ++r) {
    const auto n = static_cast<std::size_t>(counts[static_cast<std::size_t>(r)]);
    if (r < ex->rank()) my_first += n;
    total += n;
  }
  std::vector<double> all(total * width, 0.0);
  std::copy(mine.begin(), mine.end(), all.begin() + static_cast<std::ptrdiff_t>(my_first * width));
  ex->sum(all);
  return all;
}

// A face's row: its owner's global id, centroid, node count, up to 4 nodes (rest frame).
constexpr std::size_t face_row = 17;

// One side's faces from every rank in one order (owner's global id, then centroid), with this
// rank's own faces located in it: local[g] is the mesh face of global face g here (or
// not_here), global[k] the global index of the patch's k-th face.
InterfaceFaces gather_side(const Mesh& mesh, const Patch& p, Exchange* ex, std::vector<FaceIdx>& local,
                           std::vector<std::uint32_t>& global) {
  std::vector<double> mine;
  for (FaceIdx f = p.begin; f < p.end; ++f) {
    const std::uint32_t b = mesh.faces.node_offset[f], n = mesh.faces.node_offset[f + 1] - b;
    double row[face_row] = {static_cast<double>(mesh.cells.global_id[mesh.faces.owner[f]]), mesh.faces.cx[f],
                            mesh.faces.cy[f], mesh.faces.cz[f], static_cast<double>(n)};
    for (std::uint32_t k = 0; k < n && k < 4; ++k) {
      const NodeIdx v = mesh.faces.nodes[b + k];
      row[5 + 3 * k] = mesh.nodes.x[v], row[6 + 3 * k] = mesh.nodes.y[v], row[7 + 3 * k] = mesh.nodes.z[v];
    }
    mine.insert(mine.end(), row, row + face_row);
  }
  std::size_t first = 0;
  const std::vector<double> all = gather_rows(ex, mine, face_row, first);
  const std::size_t n_all = all.size() / face_row, n_mine = p.end - p.begin;
  std::vector<std::uint32_t> order(n_all);
  std::iota(order.begin(), order.end(), 0u);
  std::sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) {
    return std::lexicographical_compare(&all[a * face_row], &all[a * face_row] + 4, &all[b * face_row],
                                        &all[b * face_row] + 4);
  });
  InterfaceFaces out;
  out.offset.push_back(0);
  local.assign(n_all, not_here);
  global.assign(n_mine, 0);
  for (std::uint32_t g = 0; g < n_all; ++g) {
    const double* row = &all[order[g] * face_row];
    for (int k = 0; k < static_cast<int>(row[4]); ++k) {
      out.face_nodes.push_back(static_cast<std::uint32_t>(out.nodes.size()));
      out.nodes.push_back({row[5 + 3 * k], row[6 + 3 * k], row[7 + 3 * k]});
    }
    out.offset.push_back(static_cast<std::uint32_t>(out.face_nodes.size()));
    if (order[g] >= first && order[g] < first + n_mine) {
      const auto k = static_cast<FaceIdx>(order[g] - first);
      local[g] = p.begin + k;
      global[k] = g;
    }
  }
  return out;
}

// The surface of revolution about (hub, axis) through both sides' nodes: the largest radius and
// the axial range (the two sides are one surface meshed twice).
RevolutionSurface surface_of(const InterfaceFaces& a, const InterfaceFaces& b, const Vec3& hub, const Vec3& axis) {
  const Vec3 e = (1.0 / norm(axis)) * axis;
  RevolutionSurface s{hub, e, 0.0, 1e300, -1e300};
  for (const InterfaceFaces* side : {&a, &b})
    for (const Vec3& x : side->nodes) {
      const Vec3 d = x - hub;
      const double along = dot(d, e);
      s.radius = std::max(s.radius, norm(d - along * e));
      s.s_min = std::min(s.s_min, along), s.s_max = std::max(s.s_max, along);
    }
  return s;
}

Primitive face_state(const Mesh& mesh, const GridGeometry& geo, const PrimitiveField& prim, const GradientField* grad,
                     FaceIdx f) {
  const CellIdx c = mesh.faces.owner[f];
  const Primitive& qc = gather_primitive(prim, c);
  if (!grad) return qc;
  const Primitive q = muscl_face_state(qc, gather_gradient(*grad, c), geo.owner_offset[f]);
  return admissible(q) ? q : qc;
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

Primitive primitive_at(const double* s) { return {s[0], s[1], s[2], s[3], s[4]}; }

void accumulate(Primitive& sum, double w, const double* q) {
  sum.rho += w * q[0], sum.u += w * q[1], sum.v += w * q[2], sum.w += w * q[3], sum.p += w * q[4];
}

}  // namespace

std::vector<InterfacePatches> find_interface_patches(const Mesh& mesh, Exchange* exchange) {
  std::map<std::string, InterfacePatches> by_name;
  std::map<std::string, int> sides;
  for (std::size_t k = 0; k < mesh.patches.size(); ++k) {
    const Patch& p = mesh.patches[k];
    if (p.kind != BoundaryKind::interface) continue;
    std::string rotor;
    bool inner = false;
    if (!split_name(p.name, rotor, inner))
      throw MeshError("interface patch \"" + p.name + "\": expected interface_<R>_inner or interface_<R>_outer");
    InterfacePatches& ip = by_name[rotor];
    ip.name = rotor;
    (inner ? ip.inner_patch : ip.outer_patch) = k;
    (inner ? ip.inner_zone : ip.outer_zone) = zone_of_patch(mesh, p, exchange);
    sides[rotor] |= inner ? 1 : 2;
  }
  std::vector<InterfacePatches> out;
  for (auto& [name, ip] : by_name) {
    if (sides[name] != 3)
      throw MeshError("interface \"" + name + "\" has only its " + (sides[name] == 1 ? "inner" : "outer") +
                      " side (expected both interface_" + name + "_inner and interface_" + name + "_outer)");
    if (ip.inner_zone == ip.outer_zone)
      throw MeshError("interface \"" + name + "\" has both sides in zone \"" + mesh.zones[ip.inner_zone] + "\"");
    out.push_back(ip);
  }
  return out;
}

double relative_turn(const RigidPose& outer, const RigidPose& inner, const Vec3& axis) noexcept {
  const Quaternion& a = outer.attitude;
  const Quaternion rel = Quaternion{a.w, -a.x, -a.y, -a.z} * inner.attitude;
  const Vec3 e = (1.0 / norm(axis)) * axis;
  double phi = 2.0 * std::atan2(rel.x * e.x + rel.y * e.y + rel.z * e.z, rel.w);
  if (phi > std::numbers::pi) phi -= 2.0 * std::numbers::pi;
  if (phi <= -std::numbers::pi) phi += 2.0 * std::numbers::pi;
  return phi;
}

SlidingInterfaces::SlidingInterfaces(const Mesh& mesh, std::span<const InterfaceAxis> axes, bool conservative,
                                     Exchange* exchange)
    : mesh_(mesh), conservative_(conservative), exchange_(exchange) {
  std::size_t states = 0, geometry = 0;
  for (const InterfacePatches& ip : find_interface_patches(mesh, exchange)) {
    const auto it = std::find_if(axes.begin(), axes.end(), [&](const InterfaceAxis& a) { return a.name == ip.name; });
    if (it == axes.end())
      throw MeshError("interface \"" + ip.name + "\" of the mesh has no rotor of that name (no axis to turn about)");
    SideFaces in, out;
    const InterfaceFaces inner = gather_side(mesh, mesh.patches[ip.inner_patch], exchange, in.local, in.global);
    const InterfaceFaces outer = gather_side(mesh, mesh.patches[ip.outer_patch], exchange, out.local, out.global);
    const RevolutionSurface surface = surface_of(inner, outer, it->hub, it->axis);
    constexpr double tolerance = 1e-6;  // relative to the radius: the meshes' round-off, not their facets
    try {
      pairs_.push_back(Pair{ip, surface.axis, std::move(in), std::move(out), InterfaceSide(surface, inner, tolerance, "inner"),
                            InterfaceSide(surface, outer, tolerance, "outer"), {}, {}, {}, {}, {}, states, geometry, {}, {}, {}});
    } catch (const InterfaceError& e) {
      throw MeshError("interface \"" + ip.name + "\": " + e.what());
    }
    states += 5 * (pairs_.back().in.local.size() + pairs_.back().out.local.size());
    geometry += 5 * (pairs_.back().in.local.size() + pairs_.back().out.local.size());
  }
  states_.assign(states, 0.0);
  face_geometry_.assign(geometry, 0.0);
}

std::size_t SlidingInterfaces::pieces() const noexcept {
  std::size_t n = 0;
  for (const Pair& p : pairs_) n += p.overlap.pieces.size();
  return n;
}

std::size_t SlidingInterfaces::faces() const noexcept {
  std::size_t n = 0;
  for (const Pair& p : pairs_) n += p.in.local.size() + p.out.local.size();
  return n;
}

void SlidingInterfaces::update(std::span<const RigidPose> zone_poses, const GridGeometry& geo) {
  const auto t0 = std::chrono::steady_clock::now();
  std::fill(face_geometry_.begin(), face_geometry_.end(), 0.0);
  for (Pair& p : pairs_) {
    const RigidPose& outer = zone_poses.size() == 1 ? zone_poses[0] : zone_poses[p.patches.outer_zone];
    const RigidPose& inner = zone_poses.size() == 1 ? zone_poses[0] : zone_poses[p.patches.inner_zone];
    compute_overlap(p.inner, p.outer, relative_turn(outer, inner, p.axis), p.overlap, p.work.overlap);
    // The piece count changes as the zone turns: per-piece arrays take the pieces' capacity
    // (compute_overlap reserves a bound), so that they do not grow again step after step.
    const std::size_t room = p.overlap.pieces.capacity();
    for (std::vector<double>* v : {&p.w_inner, &p.w_outer}) v->reserve(room);
    p.by_outer.reserve(room);
    if (conservative_) p.piece_vectors.reserve(4 * room), p.work.alpha.reserve(room);
    weights_inner(p.overlap, p.w_inner);
    weights_outer(p.overlap, p.w_outer, p.work.overlap);
    const std::size_t n_outer = p.out.local.size();
    p.outer_offset.assign(n_outer + 1, 0);
    for (const OverlapPiece& piece : p.overlap.pieces) ++p.outer_offset[piece.outer + 1];
    for (std::size_t j = 0; j < n_outer; ++j) p.outer_offset[j + 1] += p.outer_offset[j];
    p.by_outer.resize(p.overlap.pieces.size());
    std::vector<std::uint32_t>& fill = p.work.fill;
    fill.assign(p.outer_offset.begin(), p.outer_offset.end() - 1);
    for (std::uint32_t k = 0; k < p.overlap.pieces.size(); ++k) p.by_outer[fill[p.overlap.pieces[k].outer]++] = k;
    for (const bool is_inner : {true, false}) {
      const SideFaces& side = is_inner ? p.in : p.out;
      const FaceIdx begin = mesh_.patches[is_inner ? p.patches.inner_patch : p.patches.outer_patch].begin;
      const std::size_t base = p.geometry_offset + (is_inner ? 0 : 5 * p.in.local.size());
      for (std::size_t k = 0; k < side.global.size(); ++k) {
        const FaceIdx f = begin + static_cast<FaceIdx>(k);
        double* g = &face_geometry_[base + 5 * side.global[k]];
        g[0] = geo.nx[f], g[1] = geo.ny[f], g[2] = geo.nz[f], g[3] = geo.area[f], g[4] = geo.vn_grid[f];
      }
    }
  }
  if (exchange_) exchange_->sum(face_geometry_);
  if (conservative_)
    for (Pair& p : pairs_) close_pieces(p);
  timing_.update_s += seconds_since(t0);
}

void SlidingInterfaces::fill_ghosts(const GridGeometry& geo, const PrimitiveField& prim, const GradientField* grad,
                                    std::vector<Primitive>& ghost) {
  const auto t0 = std::chrono::steady_clock::now();
  std::fill(states_.begin(), states_.end(), 0.0);
  for (const Pair& p : pairs_)
    for (const bool inner : {true, false}) {
      const SideFaces& side = inner ? p.in : p.out;
      const FaceIdx begin = mesh_.patches[inner ? p.patches.inner_patch : p.patches.outer_patch].begin;
      for (std::size_t k = 0; k < side.global.size(); ++k) {
        const Primitive q = face_state(mesh_, geo, prim, grad, begin + static_cast<FaceIdx>(k));
        double* s = &states_[state_index(p, inner, side.global[k])];
        s[0] = q.rho, s[1] = q.u, s[2] = q.v, s[3] = q.w, s[4] = q.p;
      }
    }
  if (exchange_) exchange_->sum(states_);

  const FaceIdx first = mesh_.faces.n_interior;
  for (const Pair& p : pairs_) {
    for (const FaceIdx f : p.in.local)
      if (f != not_here) ghost[f - first] = Primitive{0, 0, 0, 0, 0};
    for (std::size_t k = 0; k < p.overlap.pieces.size(); ++k) {
      const OverlapPiece& piece = p.overlap.pieces[k];
      const FaceIdx f = p.in.local[piece.inner];
      if (f != not_here) accumulate(ghost[f - first], p.w_inner[k], state_of(p, false, piece.outer));
    }
    for (std::uint32_t g = 0; g < p.in.local.size(); ++g) {  // a face the other side does not reach sees itself
      const FaceIdx f = p.in.local[g];
      if (f != not_here && !(ghost[f - first].rho > 0.0)) ghost[f - first] = primitive_at(state_of(p, true, g));
    }
    for (std::uint32_t j = 0; j < p.out.local.size(); ++j) {
      const FaceIdx f = p.out.local[j];
      if (f == not_here) continue;
      Primitive sum{0, 0, 0, 0, 0};
      for (std::uint32_t m = p.outer_offset[j]; m < p.outer_offset[j + 1]; ++m) {
        const std::uint32_t k = p.by_outer[m];
        accumulate(sum, p.w_outer[k], state_of(p, true, p.overlap.pieces[k].inner));
      }
      ghost[f - first] = sum.rho > 0.0 ? sum : primitive_at(state_of(p, false, j));
    }
  }
  timing_.ghosts_s += seconds_since(t0);
}

void SlidingInterfaces::close_pieces(Pair& p) {
  const std::size_t n_in = p.in.local.size(), n_out = p.out.local.size(), n = n_in + n_out;
  const std::size_t n_pieces = p.overlap.pieces.size();
  const double* g_in = &face_geometry_[p.geometry_offset];
  const double* g_out = g_in + 5 * n_in;
  // a_k: the piece's share of its inner face's (n A, vn A); alpha_k its area, the weight.
  p.piece_vectors.assign(4 * n_pieces, 0.0);
  std::vector<double>&alpha = p.work.alpha, &degree = p.work.degree;
  alpha.resize(n_pieces);
  degree.assign(n, 0.0);
  for (std::size_t k = 0; k < n_pieces; ++k) {
    const OverlapPiece& piece = p.overlap.pieces[k];
    const double* g = g_in + 5 * piece.inner;
    const double a = g[3] * p.w_inner[k];
    double* v = &p.piece_vectors[4 * k];
    v[0] = a * g[0], v[1] = a * g[1], v[2] = a * g[2], v[3] = a * g[4];
    alpha[k] = a;
    degree[piece.inner] += a, degree[n_in + piece.outer] += a;
  }
  if (p.multipliers.size() != 4 * n) p.multipliers.assign(4 * n, 0.0);
  // M x = sum over the pieces touching each face of alpha_k (x_i + x_j): the signless Laplacian
  // of the bipartite overlap graph, positive semi-definite. Four right-hand sides (n A and
  // vn A) solved together, interleaved per face, so that each pass over the pieces serves all.
  auto apply = [&](const std::vector<double>& x, std::vector<double>& y) {
    std::fill(y.begin(), y.end(), 0.0);
    for (std::size_t k = 0; k < n_pieces; ++k) {
      const std::size_t i = p.overlap.pieces[k].inner, j = n_in + p.overlap.pieces[k].outer;
      for (int c = 0; c < 4; ++c) {
        const double s = alpha[k] * (x[4 * i + c] + x[4 * j + c]);
        y[4 * i + c] += s, y[4 * j + c] += s;
      }
    }
  };
  // Each connected component of the overlap graph has one null vector, 1 on its inner faces
  // and -1 on its outer ones. Their parts of b are each component's mismatch of the two sides'
  // totals, which its pieces cannot carry: left out (least squares), as is the drift of r.
  // Each part (side, caps) is mostly one component, whose mismatch is the rims' different
  // polygons; but slivers at a rim, or a face the other side does not reach, make components of
  // their own. Left in, their mismatch grows x along their null vectors step after step, until
  // the round-off of alpha (x_i + x_j) is no longer small (resolved rotors broke down at step 1).
  std::vector<std::uint32_t>& component = p.work.component;
  overlap_components(p.overlap, component, p.work.overlap);
  const std::size_t n_components = component.empty() ? 0 : *std::max_element(component.begin(), component.end()) + 1;
  std::vector<double>&mismatch = p.work.mismatch, &count = p.work.count;
  mismatch.resize(4 * n_components);
  count.resize(n_components);
  auto project = [&](std::vector<double>& v) {
    std::fill(mismatch.begin(), mismatch.end(), 0.0);
    std::fill(count.begin(), count.end(), 0.0);
    for (std::size_t i = 0; i < n; ++i) {
      for (int c = 0; c < 4; ++c) mismatch[4 * component[i] + c] += i < n_in ? v[4 * i + c] : -v[4 * i + c];
      count[component[i]] += 1.0;
    }
    for (std::size_t i = 0; i < n; ++i)
      for (int c = 0; c < 4; ++c) {
        const double m = mismatch[4 * component[i] + c] / count[component[i]];
        v[4 * i + c] -= i < n_in ? m : -m;
      }
  };
  // b: inner faces' own vectors minus their pieces' (zero up to round-off: the weights sum to
  // 1); outer faces: minus their own vectors minus their pieces'.
  std::vector<double>&b = p.work.b, &x = p.multipliers, &r = p.work.r, &d = p.work.d, &q = p.work.q, &z = p.work.z;
  b.assign(4 * n, 0.0);
  for (std::vector<double>* v : {&r, &d, &q, &z}) v->resize(4 * n);
  for (std::size_t k = 0; k < n_pieces; ++k)
    for (int c = 0; c < 4; ++c) {
      const double vk = p.piece_vectors[4 * k + c];
      b[4 * p.overlap.pieces[k].inner + c] -= vk, b[4 * (n_in + p.overlap.pieces[k].outer) + c] -= vk;
    }
  for (std::size_t i = 0; i < n; ++i) {
    const double* g = i < n_in ? g_in + 5 * i : g_out + 5 * (i - n_in);
    const double sign = i < n_in ? 1.0 : -1.0;
    for (int c = 0; c < 4; ++c) b[4 * i + c] += sign * g[3] * (c < 3 ? g[c] : g[4]);
  }
  project(b);
  // Conjugate gradients preconditioned by the degrees (Jacobi), from the last step's
  // multipliers, to 1e-4 of each component's defects: the closure then holds to 1e-4 of the
  // O(h / R) facet mismatch, below the rim mismatch left anyway (a uniform flow drifts 2.4e-5
  // in a revolution of the sliding tests' zones, against 3.2e-5 at 1e-6 and 7e-2 unclosed),
  // in 2/3 of the iterations. Conservation does not depend on it (each piece's flux leaves
  // one cell and enters the other whatever its vector).
  apply(x, q);
  double bb[4] = {}, rr[4] = {}, rz[4] = {};
  for (std::size_t i = 0; i < 4 * n; ++i) r[i] = b[i] - q[i], bb[i % 4] += b[i] * b[i];
  project(r);
  auto precondition = [&](double* rz_out, double* rr_out) {
    for (int c = 0; c < 4; ++c) rz_out[c] = 0.0, rr_out[c] = 0.0;
    for (std::size_t i = 0; i < n; ++i)
      for (int c = 0; c < 4; ++c) {
        const std::size_t m = 4 * i + c;
        z[m] = degree[i] > 0.0 ? r[m] / degree[i] : 0.0;
        rz_out[c] += r[m] * z[m], rr_out[c] += r[m] * r[m];
      }
  };
  precondition(rz, rr);
  d = z;
  auto converged = [&] {
    for (int c = 0; c < 4; ++c)
      if (rr[c] > 1e-8 * bb[c]) return false;
    return true;
  };
  for (int it = 0; it < 2000 && !converged(); ++it, ++timing_.closure_iterations) {
    apply(d, q);
    double dq[4] = {}, step[4];
    for (std::size_t i = 0; i < 4 * n; ++i) dq[i % 4] += d[i] * q[i];
    for (int c = 0; c < 4; ++c) step[c] = dq[c] > 0.0 ? rz[c] / dq[c] : 0.0;
    for (std::size_t i = 0; i < 4 * n; ++i) x[i] += step[i % 4] * d[i], r[i] -= step[i % 4] * q[i];
    project(r);
    double rz_new[4];
    precondition(rz_new, rr);
    for (std::size_t i = 0; i < 4 * n; ++i) d[i] = z[i] + (rz[i % 4] > 0.0 ? rz_new[i % 4] / rz[i % 4] : 0.0) * d[i];
    for (int c = 0; c < 4; ++c) rz[c] = rz_new[c];
  }
  for (std::size_t k = 0; k < n_pieces; ++k) {
    const std::size_t i = p.overlap.pieces[k].inner, j = n_in + p.overlap.pieces[k].outer;
    for (int c = 0; c < 4; ++c) p.piece_vectors[4 * k + c] += alpha[k] * (x[4 * i + c] + x[4 * j + c]);
  }
}

void SlidingInterfaces::add_piece_fluxes(const SchemeParams& prm, Field5& res, std::vector<double>& spectral) const {
  const auto t0 = std::chrono::steady_clock::now();
  for (const Pair& p : pairs_)
    for (std::size_t k = 0; k < p.overlap.pieces.size(); ++k) {
      const OverlapPiece& piece = p.overlap.pieces[k];
      const FaceIdx fi = p.in.local[piece.inner], fj = p.out.local[piece.outer];
      if (fi == not_here && fj == not_here) continue;
      // The piece's closed space-time area vector, the same on every rank that holds a face.
      const double* v = &p.piece_vectors[4 * k];
      const double area = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
      const FaceFrame frame{{v[0] / area, v[1] / area, v[2] / area}, area, v[3] / area};
      const FaceFlux flux = roe_flux(primitive_at(state_of(p, true, piece.inner)),
                                     primitive_at(state_of(p, false, piece.outer)), frame, prm.roe);
      if (fi != not_here) {
        add(res, mesh_.faces.owner[fi], flux.f);
        spectral[mesh_.faces.owner[fi]] += flux.max_wave_speed * area;
      }
      if (fj != not_here) {
        subtract(res, mesh_.faces.owner[fj], flux.f);
        spectral[mesh_.faces.owner[fj]] += flux.max_wave_speed * area;
      }
    }
  timing_.fluxes_s += seconds_since(t0);
}

}  // namespace flightsim::solver
