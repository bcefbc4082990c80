// SPDX-License-Identifier: MIT
#include "meshgen/generate.hpp"

#include "meshgen/conformal_model.hpp"
#include "meshgen/geometry_error.hpp"
#include "meshgen/gmsh_scope.hpp"
#include "meshgen/model_tools.hpp"
#include "meshgen/naming.hpp"
#include "meshgen/occ_body.hpp"
#include "meshgen/occ_rotor.hpp"

#include <gmsh.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <map>
#include <sstream>

namespace flightsim::meshgen {

namespace {

using namespace detail;

std::atomic<std::size_t> runs{0};

void check_sizes(const MeshSizes& s) {
  if (!(s.far_field_radius_m > 0.0) || !(s.far_m > 0.0) || !(s.interface_m > 0.0) || !(s.growth > 0.0))
    throw GeometryError("mesh sizes, growth and far-field radius must be > 0");
  if (!(s.blade_min_m >= 0.0)) throw GeometryError("blade_min_m must be >= 0 (0: half the smallest size)");
  if (s.blade_curvature_points < 0)
    throw GeometryError("blade_curvature_points must be >= 0 (0: no sizing from curvature), not " +
                        std::to_string(s.blade_curvature_points));
}

// A nacelle's tilt zone holds its rotor at every tilt, so it is a cylinder about the tilt line
// as wide as the rotor zone's reach: an airframe part inside it (a wing under the rotor)
// would have to tilt with it. Named here rather than as an anonymous volume balance.
void refuse_tilt_zones_through(int body, const MeshRequest& r) {
  namespace occ = gmsh::model::occ;
  for (const RotorZoneSpec& z : r.rotors) {
    if (!z.tilt) continue;
    gmsh::vectorpair common;
    std::vector<gmsh::vectorpair> map;
    const int probe = add_tilt_cylinder(*z.tilt);
    occ::intersect({{3, probe}}, {{3, body}}, common, map, -1, true, false);
    occ::synchronize();
    double shared = 0.0;
    for (const auto& [dim, tag] : common)
      if (dim == 3) {
        double v = 0.0;
        occ::getMass(3, tag, v);
        shared += v;
      }
    occ::remove(common, true);
    occ::synchronize();
    if (shared > 0.0) {
      std::ostringstream os;
      os << "rotor '" << z.name << "': its tilt zone (a cylinder of radius " << z.tilt->radius_m
         << " m about the tilt line through (" << z.tilt->pivot_m[0] << ", " << z.tilt->pivot_m[1] << ", "
         << z.tilt->pivot_m[2] << ") m, holding the rotor at every tilt) cuts " << shared
         << " m^3 of the airframe; move the pivot or the rotor clear of the wing and fuselage by the zone's radius";
      throw GeometryError(os.str());
    }
  }
}

// The body zone in the current model: the far-field sphere minus the aircraft and a copy of
// every rotor zone's cylinder, with its groups and size fields.
void build_body_zone(const MeshRequest& r) {
  namespace occ = gmsh::model::occ;
  const double R_far = r.sizes.far_field_radius_m, tol = 1e-6 * R_far;
  Airframe airframe;
  if (r.body == BodyShape::multicopter) airframe = add_multicopter_body(r);
  if (r.body == BodyShape::tiltrotor) airframe = add_tiltrotor_body(r);
  const int body = airframe.volume;
  const int sphere = occ::addSphere(0.0, 0.0, 0.0, R_far);
  gmsh::vectorpair tools, out;
  double tool_volume = 0.0;
  if (body != -1) tools.emplace_back(3, body);
  for (const RotorZoneSpec& z : r.rotors) {
    if (z.tilt) {
      tools.emplace_back(3, add_tilt_cylinder(*z.tilt));
      tool_volume += M_PI * z.tilt->radius_m * z.tilt->radius_m * (z.tilt->s_max_m - z.tilt->s_min_m);
    } else {
      tools.emplace_back(3, add_zone_cylinder(z));
      tool_volume += M_PI * z.zone_radius_m * z.zone_radius_m * 2.0 * z.zone_half_height_m;
    }
  }
  occ::synchronize();
  double body_volume = 0.0;
  if (body != -1) occ::getMass(3, body, body_volume);
  if (body != -1) refuse_tilt_zones_through(body, r);
  std::vector<gmsh::vectorpair> map;
  occ::cut({{3, sphere}}, tools, out, map);
  occ::synchronize();
  int zone = -1;
  for (const auto& [dim, tag] : out)
    if (dim == 3) {
      if (zone != -1) throw GeometryError("the body zone splits into several volumes");
      zone = tag;
    }
  if (zone == -1) throw GeometryError("the body zone is empty");
  // Volume balance: a rotor zone that touches the body, another zone or the far field breaks it.
  double zone_volume = 0.0;
  occ::getMass(3, zone, zone_volume);
  const double sphere_volume = 4.0 / 3.0 * M_PI * R_far * R_far * R_far;
  const double expected = sphere_volume - body_volume - tool_volume;
  if (std::abs(zone_volume - expected) > 1e-7 * sphere_volume)
    throw GeometryError("rotor or tilt zones overlap the body or each other (volume balance off by " +
                        std::to_string(zone_volume - expected) + " m^3)");

  std::vector<int> farfield, walls, interfaces;
  std::vector<std::vector<int>> outer(r.rotors.size());
  for (const int s : boundary_surfaces(zone)) {
    const auto pts = sample_surface(s);
    if (all_on(pts, [&](const Vec3& p) { return std::abs(norm(p) - R_far) < tol; })) {
      farfield.push_back(s);
      continue;
    }
    bool on_interface = false;
    for (std::size_t i = 0; i < r.rotors.size() && !on_interface; ++i)
      if (all_on(pts, [&](const Vec3& p) {
            const RotorZoneSpec& z = r.rotors[i];
            return z.tilt ? on_tilt_boundary(*z.tilt, p, tol) : on_zone_boundary(z, p, tol);
          }))
        outer[i].push_back(s), interfaces.push_back(s), on_interface = true;
    if (!on_interface) walls.push_back(s);
  }
  physical(3, {zone}, std::string(body_zone_name));
  physical(2, farfield, std::string(farfield_name));
  if (body != -1) name_body_walls(walls, airframe.parts);
  else if (!walls.empty()) throw GeometryError("unexpected wall surfaces in the body zone");
  for (std::size_t i = 0; i < r.rotors.size(); ++i) {
    const RotorZoneSpec& z = r.rotors[i];
    physical(2, outer[i], interface_outer_name(z.tilt ? tilt_zone_name(z.name) : z.name));
  }

  std::vector<double> fields;
  if (!interfaces.empty()) fields.push_back(threshold_field(interfaces, r.sizes.interface_m, r.sizes));
  if (!walls.empty()) fields.push_back(threshold_field(walls, r.sizes.body_m, r.sizes));
  if (fields.empty()) fields.push_back(threshold_field(farfield, r.sizes.far_m, r.sizes));
  set_background(fields);
}

// The size on a pitch zone's interface: a blade cell doubled, at most the interfaces' own.
double pitch_interface_size(const MeshSizes& s) { return std::min(s.interface_m, 2.0 * s.blade_m); }

// Rotor zone i in the current model, with its groups and size fields.
void build_rotor_zone(const MeshRequest& r, std::size_t i) {
  const RotorZoneSpec& z = r.rotors[i];
  const double tol = 1e-6 * r.sizes.far_field_radius_m;
  const int zone = add_rotor_zone(z, r.sizes.disk_layers);
  std::vector<int> inner, walls;
  std::vector<std::vector<int>> pitch_outer(z.pitch ? static_cast<std::size_t>(z.blade.blades) : 0);
  for (const int s : boundary_surfaces(zone)) {
    const auto pts = sample_surface(s);
    if (all_on(pts, [&](const Vec3& p) { return on_zone_boundary(z, p, tol); })) {
      inner.push_back(s);
      continue;
    }
    bool on_pitch = false;
    for (int k = 0; k < static_cast<int>(pitch_outer.size()) && !on_pitch; ++k)
      if (all_on(pts, [&](const Vec3& p) { return on_pitch_boundary(z, k, p, tol); }))
        pitch_outer[static_cast<std::size_t>(k)].push_back(s), on_pitch = true;
    if (on_pitch) continue;
    if (z.pitch) throw GeometryError("rotor '" + z.name + "': a surface of its zone is on no interface");
    walls.push_back(s);
  }
  physical(3, {zone}, rotor_zone_name(z.name));
  physical(2, inner, interface_inner_name(z.name));
  if (z.resolved && !z.pitch) physical(2, walls, rotor_wall_name(z.name));
  else if (!walls.empty()) throw GeometryError("rotor '" + z.name + "': bladeless zone has wall surfaces");
  std::vector<double> fields{static_cast<double>(threshold_field(inner, r.sizes.interface_m, r.sizes))};
  if (!walls.empty()) fields.push_back(threshold_field(walls, r.sizes.blade_m, r.sizes));
  std::vector<int> pitch_sides;
  for (std::size_t k = 0; k < pitch_outer.size(); ++k) {
    physical(2, pitch_outer[k], interface_outer_name(pitch_zone_name(z.name, static_cast<int>(k))));
    pitch_sides.insert(pitch_sides.end(), pitch_outer[k].begin(), pitch_outer[k].end());
  }
  if (!pitch_sides.empty()) fields.push_back(threshold_field(pitch_sides, pitch_interface_size(r.sizes), r.sizes));
  set_background(fields);
}

// Blade k of rotor i in its pitch zone (the current model): the blade's walls and the pitch
// interface's inner side.
void build_pitch_zone(const MeshRequest& r, std::size_t i, int k) {
  const RotorZoneSpec& z = r.rotors[i];
  const double tol = 1e-6 * r.sizes.far_field_radius_m;
  const int zone = add_pitch_zone(z, k);
  std::vector<int> own, walls;
  for (const int s : boundary_surfaces(zone))
    (all_on(sample_surface(s), [&](const Vec3& p) { return on_pitch_boundary(z, k, p, tol); }) ? own : walls).push_back(s);
  const std::string name = pitch_zone_name(z.name, k);
  if (walls.empty()) throw GeometryError("rotor '" + z.name + "': the pitch zone of blade " + std::to_string(k) + " holds no blade");
  physical(3, {zone}, name);
  physical(2, own, interface_inner_name(name));
  physical(2, walls, pitched_blade_wall_name(z.name, k));
  set_background({static_cast<double>(threshold_field(own, pitch_interface_size(r.sizes), r.sizes)),
                  static_cast<double>(threshold_field(walls, r.sizes.blade_m, r.sizes))});
}

// Rotor i's tilt zone in the current model: its cylinder minus the rotor zone's, holding the
// rotor interface's outer side and its own interface's inner side.
void build_tilt_zone(const MeshRequest& r, std::size_t i) {
  namespace occ = gmsh::model::occ;
  const RotorZoneSpec& z = r.rotors[i];
  const TiltZoneSpec& t = *z.tilt;
  const double tol = 1e-6 * r.sizes.far_field_radius_m;
  const int cylinder = add_tilt_cylinder(t), hole = add_zone_cylinder(z);
  gmsh::vectorpair out;
  std::vector<gmsh::vectorpair> map;
  occ::cut({{3, cylinder}}, {{3, hole}}, out, map);
  occ::synchronize();
  int zone = -1;
  for (const auto& [dim, tag] : out)
    if (dim == 3) {
      if (zone != -1) throw GeometryError("rotor '" + z.name + "': its tilt zone splits into several volumes");
      zone = tag;
    }
  double volume = 0.0;
  if (zone != -1) occ::getMass(3, zone, volume);
  const double expected = M_PI * (t.radius_m * t.radius_m * (t.s_max_m - t.s_min_m) -
                                  z.zone_radius_m * z.zone_radius_m * 2.0 * z.zone_half_height_m);
  if (zone == -1 || std::abs(volume - expected) > 1e-7 * expected)
    throw GeometryError("rotor '" + z.name + "': its zone does not fit inside its tilt zone");
  std::vector<int> own, rotor_side;
  for (const int s : boundary_surfaces(zone)) {
    const auto pts = sample_surface(s);
    if (all_on(pts, [&](const Vec3& p) { return on_tilt_boundary(t, p, tol); })) own.push_back(s);
    else if (all_on(pts, [&](const Vec3& p) { return on_zone_boundary(z, p, tol); })) rotor_side.push_back(s);
    else throw GeometryError("rotor '" + z.name + "': a surface of its tilt zone is on neither interface");
  }
  physical(3, {zone}, tilt_zone_name(z.name));
  physical(2, own, interface_inner_name(tilt_zone_name(z.name)));
  physical(2, rotor_side, interface_outer_name(z.name));
  own.insert(own.end(), rotor_side.begin(), rotor_side.end());
  set_background({static_cast<double>(threshold_field(own, r.sizes.interface_m, r.sizes))});
}

// A meshed zone's nodes and its physical groups' elements, copied out of its Gmsh model.
struct MeshPiece {
  std::vector<std::size_t> node_tags;
  std::vector<double> coords;
  struct Block {
    int dim, type;
    std::string group;
    std::vector<std::size_t> nodes;
  };
  std::vector<Block> blocks;
  std::size_t cells = 0;
  std::string zone;
};

MeshPiece extract_current_model() {
  MeshPiece piece;
  std::vector<double> param;
  gmsh::model::mesh::getNodes(piece.node_tags, piece.coords, param, -1, -1, false, false);
  for (const int dim : {3, 2}) {
    gmsh::vectorpair groups;
    gmsh::model::getPhysicalGroups(groups, dim);
    for (const auto& [d, tag] : groups) {
      std::string name;
      gmsh::model::getPhysicalName(d, tag, name);
      if (dim == 3) piece.zone = name;
      for (ElementBlock& b : group_elements(d, tag)) {
        if (dim == 3) piece.cells += b.tags.size();
        piece.blocks.push_back({dim, b.type, name, std::move(b.nodes)});
      }
    }
  }
  return piece;
}

double smallest_size(const MeshSizes& s) {
  return std::min({s.body_m > 0 ? s.body_m : s.far_m, s.blade_m > 0 ? s.blade_m : s.far_m, s.interface_m});
}

void mesh_options(const MeshRequest& r, const GenerateOptions& opt) {
  const double h_min = smallest_size(r.sizes);
  const MeshSizes& s = r.sizes;
  gmsh::option::setNumber("Mesh.MeshSizeExtendFromBoundary", 0);
  gmsh::option::setNumber("Mesh.MeshSizeFromPoints", 0);
  // 12 elements per turn of curvature on top of the size fields: thin parts (the octorotor's
  // 4 cm arms) are otherwise meshed as triangular prisms, whose sharp edges wreck the flow.
  // Rotor and pitch zones: MeshSizes::blade_curvature_points (generate_mesh_unguarded).
  gmsh::option::setNumber("Mesh.MeshSizeFromCurvature", 12);
  gmsh::option::setNumber("Mesh.MeshSizeMin", 0.5 * h_min);
  gmsh::option::setNumber("Mesh.MeshSizeMax", s.far_m);
  gmsh::option::setNumber("Mesh.Algorithm", 6);     // Frontal-Delaunay surfaces
  gmsh::option::setNumber("Mesh.Algorithm3D", 10);  // HXT: parallel Delaunay, several times faster than 1
  gmsh::option::setNumber("Mesh.Optimize", opt.optimize_passes > 0 ? 1 : 0);
  gmsh::option::setNumber("Mesh.MaxNumThreads3D", std::max(1, r.threads));
}

// The current model's groups (only they: Mesh.SaveAll off) as binary .msh 4.1.
void write_current(const std::filesystem::path& out_file) {
  gmsh::option::setNumber("Mesh.MshFileVersion", 4.1);
  gmsh::option::setNumber("Mesh.Binary", 1);
  gmsh::option::setNumber("Mesh.SaveAll", 0);
  if (!out_file.parent_path().empty()) std::filesystem::create_directories(out_file.parent_path());
  gmsh::write(out_file.string());
}

// All pieces in one discrete model (node tags offset per piece), written as .msh 4.1.
void write_merged(const std::vector<MeshPiece>& pieces, const std::filesystem::path& out_file) {
  gmsh::model::add("merged");
  std::map<std::pair<int, std::string>, std::vector<int>> entities_of_group;
  std::size_t offset = 0;
  for (const MeshPiece& p : pieces) {
    const int volume = gmsh::model::addDiscreteEntity(3);
    std::vector<std::size_t> tags(p.node_tags);
    std::size_t top = 0;
    for (std::size_t& t : tags) top = std::max(top, t), t += offset;
    gmsh::model::mesh::addNodes(3, volume, tags, p.coords);
    bool volume_used = false;
    for (const MeshPiece::Block& b : p.blocks) {
      const int ent = b.dim == 3 && !volume_used ? volume : gmsh::model::addDiscreteEntity(b.dim);
      if (b.dim == 3) volume_used = true;
      std::vector<std::size_t> nodes(b.nodes);
      for (std::size_t& n : nodes) n += offset;
      gmsh::model::mesh::addElementsByType(ent, b.type, {}, nodes);
      entities_of_group[{b.dim, b.group}].push_back(ent);
    }
    offset += top;
  }
  for (const auto& [key, ents] : entities_of_group) physical(key.first, ents, key.second);
  write_current(out_file);
}

// The conformal layout: one model, meshed at once; cells counted per 3-D group.
MeshStats mesh_conformal(const MeshRequest& r, const std::filesystem::path& out_file) {
  gmsh::model::add("conformal");
  build_conformal_model(r);
  gmsh::model::mesh::generate(3);
  MeshStats st;
  gmsh::vectorpair groups;
  gmsh::model::getPhysicalGroups(groups, 3);
  for (const auto& [dim, tag] : groups) {
    ZoneCells z;
    gmsh::model::getPhysicalName(dim, tag, z.zone);
    for (const ElementBlock& b : group_elements(dim, tag)) z.cells += b.tags.size();
    if (z.cells == 0) throw GeometryError("zone '" + z.zone + "' has no cells after meshing");
    st.cells += z.cells;
    st.zones.push_back(z);
  }
  std::vector<std::size_t> node_tags;
  std::vector<double> coords, param;
  gmsh::model::mesh::getNodes(node_tags, coords, param, -1, -1, false, false);
  st.nodes = node_tags.size();
  write_current(out_file);
  return st;
}

MeshStats generate_mesh_unguarded(const MeshRequest& r, const std::filesystem::path& out_file,
                                  const GenerateOptions& opt) {
  const auto t0 = std::chrono::steady_clock::now();
  ++runs;
  check_sizes(r.sizes);
  GmshScope scope(r.threads, opt.verbose);
  mesh_options(r, opt);
  if (r.conformal_zones) {
    MeshStats st = mesh_conformal(r, out_file);
    st.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return st;
  }
  // Body first, then each rotor zone followed by its blades' pitch zones and its tilt zone.
  std::vector<MeshPiece> pieces;
  // `own_optimizer`: HXT without its own optimisation pass, then Gmsh's tetrahedron optimiser.
  // Gmsh 4.8's HXT crashed (SIGSEGV in hxtOptimizeTetrahedra) in about one meshing in seven of
  // a rotor zone with pitch zones or of a pitch zone (Delaunay instead gave 9 % more cells).
  const double h_min = smallest_size(r.sizes);
  auto mesh_piece = [&](const std::string& model, auto&& build, bool own_optimizer = false, int curvature_points = 12,
                        double size_min = 0.0) {
    gmsh::model::add(model);
    gmsh::option::setNumber("Mesh.MeshSizeFromCurvature", curvature_points);
    gmsh::option::setNumber("Mesh.MeshSizeMin", size_min > 0.0 ? size_min : 0.5 * h_min);
    // A leading edge refined below the size fields: the volume's sizes grow from the surface's
    // there (else tetrahedra span from 1 mm triangles to the blade size at once).
    gmsh::option::setNumber("Mesh.MeshSizeExtendFromBoundary", size_min > 0.0 ? 1 : 0);
    build();
    const bool optimize = opt.optimize_passes > 0;
    if (own_optimizer) gmsh::option::setNumber("Mesh.Optimize", 0);
    gmsh::model::mesh::generate(3);
    if (own_optimizer && optimize) gmsh::model::mesh::optimize("");
    if (own_optimizer) gmsh::option::setNumber("Mesh.Optimize", optimize ? 1 : 0);
    pieces.push_back(extract_current_model());
    gmsh::model::remove();
  };
  mesh_piece("body", [&] { build_body_zone(r); });
  for (std::size_t i = 0; i < r.rotors.size(); ++i) {
    const bool pitch = r.rotors[i].pitch.has_value();
    const int blade_points = r.sizes.blade_curvature_points;
    const double blade_min = r.sizes.blade_min_m;
    mesh_piece(r.rotors[i].name, [&] { build_rotor_zone(r, i); }, pitch, blade_points, blade_min);
    if (pitch)
      for (int k = 0; k < r.rotors[i].blade.blades; ++k)
        mesh_piece(pitch_zone_name(r.rotors[i].name, k), [&] { build_pitch_zone(r, i, k); }, true, blade_points, blade_min);
    if (r.rotors[i].tilt) mesh_piece(tilt_zone_name(r.rotors[i].name), [&] { build_tilt_zone(r, i); });
  }
  MeshStats st;
  for (const MeshPiece& p : pieces) {
    if (p.cells == 0) throw GeometryError("zone '" + p.zone + "' has no cells after meshing");
    st.cells += p.cells;
    st.nodes += p.node_tags.size();
    st.zones.push_back({p.zone, p.cells});
  }
  write_merged(pieces, out_file);
  st.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return st;
}

}  // namespace

MeshStats generate_mesh(const MeshRequest& r, const std::filesystem::path& out_file, const GenerateOptions& opt) {
  try {
    return generate_mesh_unguarded(r, out_file, opt);
  } catch (const std::string& gmsh_error) {  // Gmsh 4.8 throws its last error message as a string
    throw GeometryError("Gmsh: " + gmsh_error);
  }
}

std::size_t meshing_runs() noexcept { return runs.load(); }

}  // namespace flightsim::meshgen
