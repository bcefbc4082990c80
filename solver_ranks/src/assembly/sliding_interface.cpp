// SPDX-License-Identifier: MIT
#include "assembly/sliding_interface.hpp"

#include "mesh/raw_mesh.hpp"
#include "numerics/muscl.hpp"
#include "numerics/roe_flux.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>

namespace flightsim::solver {

namespace {

constexpr std::string_view prefix = "interface_";

// "interface_<R>_inner" -> (R, true); "interface_<R>_outer" -> (R, false).
bool split_name(const std::string& patch, std::string& rotor, bool& inner) {
  for (const auto& [suffix, is_inner] : {std::pair{std::string_view("_inner"), true}, {std::string_view("_outer"), false}})
    if (patch.size() > prefix.size() + suffix.size() && patch.starts_with(prefix) && patch.ends_with(suffix)) {
      rotor = patch.substr(prefix.size(), patch.size() - prefix.size() - suffix.size());
      inner = is_inner;
      return true;
    }
  return false;
}

ZoneIdx zone_of_patch(const Mesh& mesh, const Patch& p) {
  if (p.begin == p.end) throw MeshError("interface patch \"" + p.name + "\" has no faces");
  const ZoneIdx z = mesh.cells.zone[mesh.faces.owner[p.begin]];
  for (FaceIdx f = p.begin; f < p.end; ++f)
    if (mesh.cells.zone[mesh.faces.owner[f]] != z)
      throw MeshError("interface patch \"" + p.name + "\" borders zones \"" + mesh.zones[z] + "\" and \"" +
                      mesh.zones[mesh.cells.zone[mesh.faces.owner[f]]] + "\" (one side must lie in one zone)");
  return z;
}

InterfaceFaces faces_of(const Mesh& mesh, const Patch& p) {
  InterfaceFaces out;
  std::map<NodeIdx, std::uint32_t> local;
  out.offset.push_back(0);
  for (FaceIdx f = p.begin; f < p.end; ++f) {
    for (std::uint32_t k = mesh.faces.node_offset[f]; k < mesh.faces.node_offset[f + 1]; ++k) {
      const NodeIdx v = mesh.faces.nodes[k];
      const auto [it, fresh] = local.emplace(v, static_cast<std::uint32_t>(out.nodes.size()));
      if (fresh) out.nodes.push_back({mesh.nodes.x[v], mesh.nodes.y[v], mesh.nodes.z[v]});
      out.face_nodes.push_back(it->second);
    }
    out.offset.push_back(static_cast<std::uint32_t>(out.face_nodes.size()));
  }
  return out;
}

// The surface of revolution about (hub, axis) through both sides' nodes: the largest radius and
// the axial range (the solver's sides are one surface meshed twice).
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
  return q.rho > 0.0 && q.p > 0.0 ? q : qc;
}

void accumulate(Primitive& sum, double w, const Primitive& q) {
  sum.rho += w * q.rho, sum.u += w * q.u, sum.v += w * q.v, sum.w += w * q.w, sum.p += w * q.p;
}

}  // namespace

std::vector<InterfacePatches> find_interface_patches(const Mesh& mesh) {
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
    (inner ? ip.inner_zone : ip.outer_zone) = zone_of_patch(mesh, p);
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

SlidingInterfaces::SlidingInterfaces(const Mesh& mesh, std::span<const InterfaceAxis> axes, bool conservative)
    : mesh_(mesh), conservative_(conservative) {
  for (const InterfacePatches& ip : find_interface_patches(mesh)) {
    const auto it = std::find_if(axes.begin(), axes.end(), [&](const InterfaceAxis& a) { return a.name == ip.name; });
    if (it == axes.end())
      throw MeshError("interface \"" + ip.name + "\" of the mesh has no rotor of that name (no axis to turn about)");
    const InterfaceFaces inner = faces_of(mesh, mesh.patches[ip.inner_patch]);
    const InterfaceFaces outer = faces_of(mesh, mesh.patches[ip.outer_patch]);
    const RevolutionSurface surface = surface_of(inner, outer, it->hub, it->axis);
    constexpr double tolerance = 1e-6;  // relative to the radius: the meshes' round-off, not their facets
    try {
      pairs_.push_back(Pair{ip, surface.axis, InterfaceSide(surface, inner, tolerance),
                            InterfaceSide(surface, outer, tolerance), {}, {}, {}, {}, {}});
    } catch (const InterfaceError& e) {
      throw MeshError("interface \"" + ip.name + "\": " + e.what());
    }
  }
  const std::vector<RigidPose> rest(mesh.zones.size());
  update(rest);
}

std::size_t SlidingInterfaces::pieces() const noexcept {
  std::size_t n = 0;
  for (const Pair& p : pairs_) n += p.overlap.pieces.size();
  return n;
}

void SlidingInterfaces::update(std::span<const RigidPose> zone_poses) {
  for (Pair& p : pairs_) {
    const RigidPose& outer = zone_poses.size() == 1 ? zone_poses[0] : zone_poses[p.patches.outer_zone];
    const RigidPose& inner = zone_poses.size() == 1 ? zone_poses[0] : zone_poses[p.patches.inner_zone];
    p.overlap = compute_overlap(p.inner, p.outer, relative_turn(outer, inner, p.axis));
    p.w_inner = weights_inner(p.overlap);
    p.w_outer = weights_outer(p.overlap);
    const std::size_t n_outer = p.overlap.outer_param_area.size();
    p.outer_offset.assign(n_outer + 1, 0);
    for (const OverlapPiece& piece : p.overlap.pieces) ++p.outer_offset[piece.outer + 1];
    for (std::size_t j = 0; j < n_outer; ++j) p.outer_offset[j + 1] += p.outer_offset[j];
    p.by_outer.resize(p.overlap.pieces.size());
    std::vector<std::uint32_t> fill(p.outer_offset.begin(), p.outer_offset.end() - 1);
    for (std::uint32_t k = 0; k < p.overlap.pieces.size(); ++k) p.by_outer[fill[p.overlap.pieces[k].outer]++] = k;
  }
}

void SlidingInterfaces::fill_ghosts(const GridGeometry& geo, const PrimitiveField& prim, const GradientField* grad,
                                    std::vector<Primitive>& ghost) const {
  const FaceIdx first = mesh_.faces.n_interior;
  for (const Pair& p : pairs_) {
    const FaceIdx in0 = mesh_.patches[p.patches.inner_patch].begin, out0 = mesh_.patches[p.patches.outer_patch].begin;
    const FaceIdx n_in = mesh_.patches[p.patches.inner_patch].end - in0;
    for (FaceIdx i = 0; i < n_in; ++i) ghost[in0 + i - first] = Primitive{0, 0, 0, 0, 0};
    for (std::size_t k = 0; k < p.overlap.pieces.size(); ++k) {
      const OverlapPiece& piece = p.overlap.pieces[k];
      accumulate(ghost[in0 + piece.inner - first], p.w_inner[k], face_state(mesh_, geo, prim, grad, out0 + piece.outer));
    }
    // A face the other side does not reach (none should: both are one surface) sees itself.
    for (FaceIdx i = 0; i < n_in; ++i)
      if (!(ghost[in0 + i - first].rho > 0.0)) ghost[in0 + i - first] = face_state(mesh_, geo, prim, grad, in0 + i);
    for (std::size_t j = 0; j + 1 < p.outer_offset.size(); ++j) {
      Primitive sum{0, 0, 0, 0, 0};
      for (std::uint32_t m = p.outer_offset[j]; m < p.outer_offset[j + 1]; ++m) {
        const std::uint32_t k = p.by_outer[m];
        accumulate(sum, p.w_outer[k], face_state(mesh_, geo, prim, grad, in0 + p.overlap.pieces[k].inner));
      }
      ghost[out0 + j - first] = sum.rho > 0.0 ? sum : face_state(mesh_, geo, prim, grad, out0 + static_cast<FaceIdx>(j));
    }
  }
}

ResidualStats SlidingInterfaces::add_piece_fluxes(const GridGeometry& geo, const PrimitiveField& prim,
                                                  const GradientField& grad, const SchemeParams& prm, Field5& res,
                                                  std::vector<double>& spectral) const {
  const GradientField* g = prm.reconstruction != Reconstruction::first_order ? &grad : nullptr;
  for (const Pair& p : pairs_) {
    const FaceIdx in0 = mesh_.patches[p.patches.inner_patch].begin, out0 = mesh_.patches[p.patches.outer_patch].begin;
    for (std::size_t k = 0; k < p.overlap.pieces.size(); ++k) {
      const FaceIdx fi = in0 + p.overlap.pieces[k].inner, fj = out0 + p.overlap.pieces[k].outer;
      const double area = geo.area[fi] * p.w_inner[k];
      const FaceFrame frame{{geo.nx[fi], geo.ny[fi], geo.nz[fi]}, area, geo.vn_grid[fi]};
      const FaceFlux flux =
          roe_flux(face_state(mesh_, geo, prim, g, fi), face_state(mesh_, geo, prim, g, fj), frame, prm.roe);
      const CellIdx ci = mesh_.faces.owner[fi], cj = mesh_.faces.owner[fj];
      add(res, ci, flux.f);
      subtract(res, cj, flux.f);
      spectral[ci] += flux.max_wave_speed * area;
      spectral[cj] += flux.max_wave_speed * area;
    }
  }
  return {};
}

}  // namespace flightsim::solver
