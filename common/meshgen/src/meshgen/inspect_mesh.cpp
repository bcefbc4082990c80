// SPDX-License-Identifier: MIT
#include "meshgen/inspect_mesh.hpp"

#include "meshgen/gmsh_scope.hpp"
#include "meshgen/model_tools.hpp"
#include "geometry/vec3.hpp"

#include <gmsh.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <map>
#include <set>
#include <unordered_map>

namespace flightsim::meshgen {

namespace {

constexpr int gmsh_tetra = 4;

struct NodeTable {
  std::unordered_map<std::size_t, Vec3> xyz;
  Vec3 at(std::size_t t) const { return xyz.at(t); }
};

// A face by its sorted node tags (a triangle's fourth is 0).
using FaceKey = std::array<std::size_t, 4>;
struct FaceKeyHash {
  std::size_t operator()(const FaceKey& k) const noexcept {
    std::size_t h = 1469598103934665603ull;
    for (const std::size_t v : k) h = (h ^ v) * 1099511628211ull;
    return h;
  }
};
FaceKey face_key(std::array<std::size_t, 4> n, int count) {
  if (count == 3) n[3] = 0;
  std::sort(n.begin(), n.end());  // a triangle's 0 sorts first, the same for every copy
  return n;
}

// Local faces of the linear 3-D shapes (Gmsh node order); -1 ends a triangle.
using LocalFaces = std::vector<std::array<int, 4>>;
const LocalFaces* faces_of(int gmsh_type) {
  static const LocalFaces tet{{0, 1, 2, -1}, {0, 1, 3, -1}, {0, 2, 3, -1}, {1, 2, 3, -1}};
  static const LocalFaces hex{{0, 1, 2, 3}, {4, 5, 6, 7}, {0, 1, 5, 4}, {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}};
  static const LocalFaces prism{{0, 1, 2, -1}, {3, 4, 5, -1}, {0, 1, 4, 3}, {1, 2, 5, 4}, {2, 0, 3, 5}};
  static const LocalFaces pyramid{{0, 1, 2, 3}, {0, 1, 4, -1}, {1, 2, 4, -1}, {2, 3, 4, -1}, {3, 0, 4, -1}};
  switch (gmsh_type) {
    case 4: return &tet;
    case 5: return &hex;
    case 6: return &prism;
    case 7: return &pyramid;
    default: return nullptr;
  }
}

struct FaceUse {
  int cells = 0;
  int zone = -1;     // index of the zone of the (last) cell it bounds
  bool grouped = false;
};

}  // namespace

MeshInventory inspect_mesh(const std::filesystem::path& file) {
  if (!std::filesystem::exists(file)) throw std::runtime_error("mesh file not found: " + file.string());
  GmshScope scope;
  try {
    gmsh::open(file.string());
  } catch (const std::string& e) {
    throw std::runtime_error("cannot read mesh " + file.string() + ": " + e);
  }
  MeshInventory inv;
  NodeTable nodes;
  {
    std::vector<std::size_t> tags;
    std::vector<double> c, p;
    gmsh::model::mesh::getNodes(tags, c, p, -1, -1, false, false);
    for (std::size_t i = 0; i < tags.size(); ++i) nodes.xyz[tags[i]] = {c[3 * i], c[3 * i + 1], c[3 * i + 2]};
  }
  std::unordered_map<std::size_t, std::uint64_t> zones_of_node;  // bit z: used by zone z (first 64 zones)
  std::unordered_map<FaceKey, FaceUse, FaceKeyHash> faces;
  gmsh::vectorpair groups;
  gmsh::model::getPhysicalGroups(groups, 3);
  int bodies = 0;
  // Turning zones by their interfaces' infix: rotor_<R> -> R, tilt_<R> -> tilt_<R>,
  // pitch_<R>_<k> -> pitch_<R>_<k>.
  std::map<std::string, int> turning_zones;
  std::map<std::string, std::string> zone_of_infix;
  for (const auto& [dim, tag] : groups) {
    ZoneInfo z;
    gmsh::model::getPhysicalName(dim, tag, z.name);
    const int index = static_cast<int>(inv.zones.size());
    const std::uint64_t bit = index < 64 ? std::uint64_t{1} << index : 0;
    if (z.name == body_zone_name) ++bodies;
    else if (const auto r = rotor_of_zone(z.name)) turning_zones[*r] = index, zone_of_infix[*r] = z.name;
    else if (tilting_rotor_of_zone(z.name) || pitched_blade_of_zone(z.name))
      turning_zones[z.name] = index, zone_of_infix[z.name] = z.name;
    else
      inv.issues.push_back("volume group '" + z.name +
                           "' is neither 'body' nor 'rotor_<name>' nor 'tilt_<name>' nor 'pitch_<name>_<blade>'");
    for (const detail::ElementBlock& blk : detail::group_elements(dim, tag)) {
      z.cells += blk.tags.size();
      const LocalFaces* local = faces_of(blk.type);
      if (!local) {
        inv.issues.push_back("zone '" + z.name + "' holds elements of Gmsh type " + std::to_string(blk.type) +
                             " (expected linear tetrahedra, hexahedra, prisms or pyramids)");
        continue;
      }
      const std::size_t nn = blk.nodes.size() / blk.tags.size();
      for (const std::size_t n : blk.nodes) zones_of_node[n] |= bit;
      for (std::size_t k = 0; k + nn <= blk.nodes.size(); k += nn) {
        for (const auto& f : *local) {
          const int count = f[3] < 0 ? 3 : 4;
          std::array<std::size_t, 4> n{};
          for (int q = 0; q < count; ++q) n[static_cast<std::size_t>(q)] = blk.nodes[k + static_cast<std::size_t>(f[static_cast<std::size_t>(q)])];
          FaceUse& use = faces[face_key(n, count)];
          ++use.cells;
          use.zone = index;
        }
        if (blk.type != gmsh_tetra) continue;
        const Vec3 a = nodes.at(blk.nodes[k]), b = nodes.at(blk.nodes[k + 1]), c = nodes.at(blk.nodes[k + 2]),
                   d = nodes.at(blk.nodes[k + 3]);
        z.volume_m3 += std::abs(dot(b - a, cross(c - a, d - a))) / 6.0;
      }
    }
    inv.zones.push_back(z);
  }
  if (bodies != 1) inv.issues.push_back("expected exactly one volume group 'body', found " + std::to_string(bodies));
  if (inv.zones.size() > 64) inv.issues.push_back("more than 64 zones: node sharing checked for the first 64 only");
  auto shared_between = [&](int a, int b) {
    if (a < 0 || b < 0 || a >= 64 || b >= 64) return std::size_t{0};
    const std::uint64_t both = (std::uint64_t{1} << a) | (std::uint64_t{1} << b);
    return static_cast<std::size_t>(std::count_if(zones_of_node.begin(), zones_of_node.end(),
                                                  [&](const auto& kv) { return (kv.second & both) == both; }));
  };

  // The zone holding a turning zone: a pitch zone's rotor zone, a rotor's nacelle's tilt
  // zone, else the body.
  auto parent_of = [&](const std::string& infix) {
    if (const auto blade = pitched_blade_of_zone(infix)) return rotor_zone_name(blade->rotor);
    const std::string tilt = tilt_zone_name(infix);
    return !tilting_rotor_of_zone(infix) && turning_zones.count(tilt) ? tilt : std::string(body_zone_name);
  };
  auto zone_named = [&](const std::string& infix) {
    const auto it = zone_of_infix.find(infix);
    return it != zone_of_infix.end() ? it->second : rotor_zone_name(infix);
  };

  gmsh::model::getPhysicalGroups(groups, 2);
  std::map<std::string, int> inner, outer;
  for (const auto& [dim, tag] : groups) {
    SurfaceGroupInfo g;
    gmsh::model::getPhysicalName(dim, tag, g.name);
    g.meaning = parse_surface_group(g.name);
    std::set<std::string> zones;
    std::size_t inside = 0, loose = 0;
    std::vector<int> ents;
    gmsh::model::getEntitiesForPhysicalGroup(dim, tag, ents);
    for (const int e : ents) {
      std::vector<int> types;
      std::vector<std::vector<std::size_t>> etags, enodes;
      gmsh::model::mesh::getElements(types, etags, enodes, 2, e);
      for (std::size_t t = 0; t < types.size(); ++t) {
        const int nn = types[t] == 2 ? 3 : types[t] == 3 ? 4 : 0;
        if (nn == 0) {
          inv.issues.push_back("group '" + g.name + "' holds elements that are neither triangles nor quads");
          continue;
        }
        const auto un = static_cast<std::size_t>(nn);
        g.faces += etags[t].size();
        for (std::size_t k = 0; k + un <= enodes[t].size(); k += un) {
          const Vec3 a = nodes.at(enodes[t][k]), b = nodes.at(enodes[t][k + 1]), c = nodes.at(enodes[t][k + 2]);
          g.area_m2 += 0.5 * norm(cross(b - a, c - a));
          if (nn == 4) g.area_m2 += 0.5 * norm(cross(c - a, nodes.at(enodes[t][k + 3]) - a));
          std::array<std::size_t, 4> n{};
          for (std::size_t q = 0; q < un; ++q) n[q] = enodes[t][k + q];
          const auto it = faces.find(face_key(n, nn));
          if (it == faces.end()) {
            ++loose, zones.insert("(none)");
            continue;
          }
          it->second.grouped = true;
          if (it->second.cells > 1) ++inside;
          zones.insert(inv.zones[static_cast<std::size_t>(it->second.zone)].name);
        }
      }
    }
    if (inside > 0)
      inv.issues.push_back("group '" + g.name + "': " + std::to_string(inside) +
                           " faces lie inside the mesh (between two cells); the solver takes grouped faces as boundaries");
    if (loose > 0) inv.issues.push_back("group '" + g.name + "': " + std::to_string(loose) + " faces bound no cell");
    if (zones.size() == 1) g.zone = *zones.begin();
    else inv.issues.push_back("group '" + g.name + "' is not in exactly one zone");
    const std::string rotor_zone = g.meaning.role == GroupRole::rotor_wall ? rotor_zone_name(g.meaning.rotor)
                                                                            : zone_named(g.meaning.rotor);
    switch (g.meaning.role) {
      case GroupRole::unknown:
        inv.issues.push_back("surface group '" + g.name + "' has no known role (farfield*, wall_body*, wall_<rotor>*, "
                             "interface_<rotor>_inner, interface_<rotor>_outer)");
        break;
      case GroupRole::farfield:
      case GroupRole::body_wall:
        if (g.zone != body_zone_name) inv.issues.push_back("group '" + g.name + "' must bound the body zone");
        break;
      case GroupRole::interface_outer:
        if (g.zone != parent_of(g.meaning.rotor))
          inv.issues.push_back("group '" + g.name + "' must bound zone '" + parent_of(g.meaning.rotor) + "'");
        break;
      case GroupRole::rotor_wall: {
        // In its rotor's zone, or (wall_<R>_blade<k>) in that blade's pitch zone.
        bool in_own = false;
        if (const auto r = rotor_of_zone(g.zone)) in_own = mesh_naming::is_rotor_wall(g.name, *r);
        else if (const auto b = pitched_blade_of_zone(g.zone)) in_own = g.name == pitched_blade_wall_name(b->rotor, b->blade);
        if (!in_own && g.zone != rotor_zone)
          inv.issues.push_back("group '" + g.name + "' must bound zone '" + rotor_zone + "'");
        break;
      }
      case GroupRole::interface_inner:
        if (g.zone != rotor_zone) inv.issues.push_back("group '" + g.name + "' must bound zone '" + rotor_zone + "'");
        break;
    }
    if (g.meaning.role == GroupRole::interface_inner) inner[g.meaning.rotor] = static_cast<int>(inv.groups.size());
    if (g.meaning.role == GroupRole::interface_outer) outer[g.meaning.rotor] = static_cast<int>(inv.groups.size());
    inv.groups.push_back(g);
  }
  const std::size_t open = static_cast<std::size_t>(
      std::count_if(faces.begin(), faces.end(), [](const auto& kv) { return kv.second.cells == 1 && !kv.second.grouped; }));
  if (open > 0) inv.issues.push_back(std::to_string(open) + " boundary faces are in no surface group");

  for (const auto& [r, zone] : turning_zones) {
    const auto i = inner.find(r), o = outer.find(r);
    const std::string parent = parent_of(r);
    int parent_index = -1;
    for (std::size_t k = 0; k < inv.zones.size(); ++k)
      if (inv.zones[k].name == parent) parent_index = static_cast<int>(k);
    if (parent_index < 0) {
      inv.issues.push_back("zone '" + zone_named(r) + "' has no parent zone '" + parent + "'");
      continue;
    }
    const std::size_t with_parent = shared_between(zone, parent_index);
    for (const auto& [other, other_zone] : turning_zones)
      if (other > r && shared_between(zone, other_zone) > 0)
        inv.issues.push_back("zones '" + zone_named(r) + "' and '" + zone_named(other) + "' share nodes");
    if (i == inner.end() && o == outer.end()) {
      // Conformal: the zone is part of one mesh with the body zone.
      if (with_parent == 0)
        inv.issues.push_back("rotor zone '" + rotor_zone_name(r) + "' has no interface groups and shares no node with "
                             "'body' (neither sliding nor conformal)");
      else ++inv.conformal_zones;
      continue;
    }
    if (i == inner.end() || o == outer.end()) {
      inv.issues.push_back("zone '" + zone_named(r) + "' lacks interface_" + r + "_inner or _outer");
      continue;
    }
    if (with_parent > 0)
      inv.issues.push_back(std::to_string(with_parent) + " nodes are shared by '" + zone_named(r) + "' and '" + parent +
                           "' (a sliding interface must be meshed independently on each side)");
    // The two sides discretise one surface: their areas agree to the chord error of the
    // coarser side (well under 1 % for 20+ faces around the circumference).
    const double ai = inv.groups[static_cast<std::size_t>(i->second)].area_m2;
    const double ao = inv.groups[static_cast<std::size_t>(o->second)].area_m2;
    if (std::abs(ai - ao) > 0.01 * std::max(ai, ao))
      inv.issues.push_back("interface '" + r + "': the two sides' areas differ by more than 1 %");
    ++inv.interface_pairs;
  }
  for (const auto& [r, idx] : inner)
    if (!turning_zones.count(r)) inv.issues.push_back("interface group for '" + r + "' without zone " + zone_named(r));
  return inv;
}

}  // namespace flightsim::meshgen
