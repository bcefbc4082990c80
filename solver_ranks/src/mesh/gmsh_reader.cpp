// SPDX-License-Identifier: MIT
#include "mesh/gmsh_reader.hpp"

#include <gmsh.h>

#include <sstream>
#include <unordered_map>

namespace flightsim::solver {

GmshSession::GmshSession() {
  gmsh::initialize(0, nullptr, false);
  gmsh::option::setNumber("General.Terminal", 0);
}
GmshSession::~GmshSession() { gmsh::finalize(); }

namespace {

// Gmsh element type numbers (gmsh manual, "MSH file format").
constexpr int gmsh_triangle = 2, gmsh_quad = 3, gmsh_tetra = 4, gmsh_hexa = 5, gmsh_prism = 6, gmsh_pyramid = 7;

bool cell_shape_of(int type, CellShape& s) {
  switch (type) {
    case gmsh_tetra: s = CellShape::tetra; return true;
    case gmsh_hexa: s = CellShape::hexa; return true;
    case gmsh_prism: s = CellShape::prism; return true;
    case gmsh_pyramid: s = CellShape::pyramid; return true;
    default: return false;
  }
}

// Zones are the 3-D physical groups: once a file names any, every cell must be in exactly one.
void read_zones(RawMesh& raw) {
  gmsh::vectorpair volumes;
  gmsh::model::getPhysicalGroups(volumes, 3);
  if (volumes.empty()) return;
  raw.zones.clear();
  std::unordered_map<std::size_t, ZoneIdx> zone_of_tag;
  std::ostringstream bad;
  std::vector<int> types;
  std::vector<std::vector<std::size_t>> elem_tags, elem_nodes;
  for (const auto& [dim, tag] : volumes) {
    std::string name;
    gmsh::model::getPhysicalName(dim, tag, name);
    if (name.empty()) name = "physical volume " + std::to_string(tag) + " (unnamed)";
    const auto z = static_cast<ZoneIdx>(raw.zones.size());
    raw.zones.push_back(name);
    std::vector<int> entities;
    gmsh::model::getEntitiesForPhysicalGroup(dim, tag, entities);
    for (const int ent : entities) {
      gmsh::model::mesh::getElements(types, elem_tags, elem_nodes, 3, ent);
      for (const auto& tags : elem_tags)
        for (const std::size_t t : tags)
          if (const auto [it, fresh] = zone_of_tag.emplace(t, z); !fresh && it->second != z)
            bad << "element " << t << " is in two volume groups (\"" << raw.zones[it->second] << "\" and \"" << name
                << "\")\n";
    }
  }
  std::size_t orphans = 0;
  for (RawCell& c : raw.cells) {
    const auto it = zone_of_tag.find(c.tag);
    if (it != zone_of_tag.end()) c.zone = it->second;
    else if (orphans++ < 5)
      bad << "element " << c.tag << " is in no volume group (the file names zones, so every cell needs one)\n";
  }
  if (orphans > 5) bad << "... " << orphans << " elements in no volume group in all\n";
  if (!bad.str().empty()) throw MeshError(bad.str());
}

}  // namespace

RawMesh raw_mesh_from_gmsh_model() {
  RawMesh raw;
  std::vector<std::size_t> node_tags;
  std::vector<double> coord, param;
  gmsh::model::mesh::getNodes(node_tags, coord, param, -1, -1, false, false);
  std::unordered_map<std::size_t, NodeIdx> index_of;
  index_of.reserve(node_tags.size());
  raw.nodes.x.reserve(node_tags.size());
  for (std::size_t i = 0; i < node_tags.size(); ++i) {
    if (!index_of.emplace(node_tags[i], static_cast<NodeIdx>(raw.nodes.x.size())).second) continue;
    raw.nodes.x.push_back(coord[3 * i]);
    raw.nodes.y.push_back(coord[3 * i + 1]);
    raw.nodes.z.push_back(coord[3 * i + 2]);
  }
  std::ostringstream bad;
  auto node = [&](std::size_t tag) -> NodeIdx {
    const auto it = index_of.find(tag);
    if (it == index_of.end()) throw MeshError("element refers to missing node " + std::to_string(tag));
    return it->second;
  };

  std::vector<int> types;
  std::vector<std::vector<std::size_t>> elem_tags, elem_nodes;
  gmsh::model::mesh::getElements(types, elem_tags, elem_nodes, 3, -1);
  for (std::size_t t = 0; t < types.size(); ++t) {
    CellShape shape{};
    if (!cell_shape_of(types[t], shape)) {
      std::string name;
      int dim = 0, order = 0, n_nodes = 0, n_primary = 0;
      std::vector<double> local;
      gmsh::model::mesh::getElementProperties(types[t], name, dim, order, n_nodes, local, n_primary);
      bad << "unsupported 3-D element type " << types[t] << " (" << name << ", " << elem_tags[t].size()
          << " elements, first tag " << elem_tags[t].front() << "): only linear tetra, hexa, prism, pyramid\n";
      continue;
    }
    const int nn = n_cell_nodes(shape);
    for (std::size_t e = 0; e < elem_tags[t].size(); ++e) {
      RawCell c{shape, elem_tags[t][e], {}};
      for (int k = 0; k < nn; ++k) c.nodes[k] = node(elem_nodes[t][nn * e + k]);
      raw.cells.push_back(c);
    }
  }
  if (!bad.str().empty()) throw MeshError(bad.str());
  read_zones(raw);

  gmsh::vectorpair groups;
  gmsh::model::getPhysicalGroups(groups, 2);
  for (const auto& [dim, tag] : groups) {
    RawBoundaryGroup g;
    gmsh::model::getPhysicalName(dim, tag, g.name);
    if (g.name.empty()) g.name = "physical surface " + std::to_string(tag) + " (unnamed)";
    std::vector<int> entities;
    gmsh::model::getEntitiesForPhysicalGroup(dim, tag, entities);
    for (const int ent : entities) {
      gmsh::model::mesh::getElements(types, elem_tags, elem_nodes, 2, ent);
      for (std::size_t t = 0; t < types.size(); ++t) {
        if (types[t] != gmsh_triangle && types[t] != gmsh_quad) {
          bad << "unsupported boundary element type " << types[t] << " in group \"" << g.name << "\"\n";
          continue;
        }
        const std::uint8_t nn = types[t] == gmsh_triangle ? 3 : 4;
        for (std::size_t e = 0; e < elem_tags[t].size(); ++e) {
          RawFace f{nn, {}};
          for (int k = 0; k < nn; ++k) f.nodes[k] = node(elem_nodes[t][nn * e + k]);
          g.faces.push_back(f);
        }
      }
    }
    raw.groups.push_back(std::move(g));
  }
  if (!bad.str().empty()) throw MeshError(bad.str());
  return raw;
}

RawMesh read_gmsh_file(const std::filesystem::path& file) {
  if (!std::filesystem::exists(file)) throw MeshError("mesh file not found: " + file.string());
  GmshSession session;
  try {
    gmsh::open(file.string());
  } catch (const std::exception& e) {
    throw MeshError("cannot read mesh file " + file.string() + ": " + e.what());
  } catch (...) {
    throw MeshError("cannot read mesh file " + file.string());
  }
  return raw_mesh_from_gmsh_model();
}

}  // namespace flightsim::solver
