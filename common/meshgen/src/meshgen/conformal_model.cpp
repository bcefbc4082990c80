// SPDX-License-Identifier: MIT
#include "meshgen/conformal_model.hpp"

#include "meshgen/geometry_error.hpp"
#include "meshgen/model_tools.hpp"
#include "meshgen/naming.hpp"
#include "meshgen/occ_body.hpp"
#include "meshgen/occ_rotor.hpp"

#include <gmsh.h>

#include <algorithm>
#include <cmath>
#include <set>

namespace flightsim::meshgen::detail {

namespace {

double volume_of(int tag) {
  double v = 0.0;
  gmsh::model::occ::getMass(3, tag, v);
  return v;
}

std::vector<int> volumes_in(const gmsh::vectorpair& dimtags) {
  std::vector<int> v;
  for (const auto& [dim, tag] : dimtags)
    if (dim == 3) v.push_back(tag);
  return v;
}

}  // namespace

void build_conformal_model(const MeshRequest& r) {
  namespace occ = gmsh::model::occ;
  for (const RotorZoneSpec& z : r.rotors)
    if (z.resolved)
      throw GeometryError("rotor '" + z.name + "': the conformal layout takes bladeless zones only (resolved blades "
                          "turn: use the sliding layout)");
  const double R_far = r.sizes.far_field_radius_m, tol = 1e-6 * R_far;
  Airframe airframe;
  if (r.body == BodyShape::multicopter) airframe = add_multicopter_body(r);
  if (r.body == BodyShape::tiltrotor) airframe = add_tiltrotor_body(r);
  const int body = airframe.volume;
  int fluid = occ::addSphere(0.0, 0.0, 0.0, R_far);
  occ::synchronize();
  const double sphere_volume = volume_of(fluid);
  double body_volume = 0.0;
  if (body != -1) {
    body_volume = volume_of(body);
    gmsh::vectorpair out;
    std::vector<gmsh::vectorpair> map;
    occ::cut({{3, fluid}}, {{3, body}}, out, map);
    occ::synchronize();
    const auto v = volumes_in(out);
    if (v.size() != 1) throw GeometryError("the far field minus the aircraft is not one volume");
    fluid = v.front();
  }
  gmsh::vectorpair tools;
  double cylinders_volume = 0.0;
  for (const RotorZoneSpec& z : r.rotors) {
    tools.emplace_back(3, add_zone_cylinder(z));
    cylinders_volume += M_PI * z.zone_radius_m * z.zone_radius_m * 2.0 * z.zone_half_height_m;
  }
  gmsh::vectorpair out;
  std::vector<gmsh::vectorpair> map;  // objects first, then the tools in order
  occ::fragment({{3, fluid}}, tools, out, map);
  occ::synchronize();

  std::vector<int> zone_of_rotor;
  std::set<int> rotor_volumes;
  for (std::size_t i = 0; i < r.rotors.size(); ++i) {
    const auto v = volumes_in(map.at(1 + i));
    const double expected = M_PI * r.rotors[i].zone_radius_m * r.rotors[i].zone_radius_m * 2.0 *
                            r.rotors[i].zone_half_height_m;
    if (v.size() != 1 || std::abs(volume_of(v.front()) - expected) > 1e-6 * expected)
      throw GeometryError("rotor zone '" + r.rotors[i].name + "' overlaps the aircraft, the far field or another zone");
    zone_of_rotor.push_back(v.front());
    rotor_volumes.insert(v.front());
  }
  std::vector<int> outer;
  for (const int v : volumes_in(out))
    if (!rotor_volumes.count(v)) outer.push_back(v);
  if (outer.size() != 1) throw GeometryError("the body zone splits into " + std::to_string(outer.size()) + " volumes");
  // Volume balance: a zone that touches the body or another zone breaks it.
  const double expected = sphere_volume - body_volume - cylinders_volume;
  if (std::abs(volume_of(outer.front()) - expected) > 1e-7 * sphere_volume)
    throw GeometryError("rotor zones overlap the body or each other (volume balance off by " +
                        std::to_string(volume_of(outer.front()) - expected) + " m^3)");

  std::set<int> cylinder_faces;
  for (const int v : zone_of_rotor)
    for (const int s : boundary_surfaces(v)) cylinder_faces.insert(s);
  const std::vector<int> outer_faces = boundary_surfaces(outer.front());
  for (const int s : cylinder_faces)
    if (!std::binary_search(outer_faces.begin(), outer_faces.end(), s))
      throw GeometryError("a rotor zone's surface is not shared with the body zone (zone touching the aircraft?)");
  std::vector<int> farfield, walls;
  for (const int s : outer_faces) {
    if (cylinder_faces.count(s)) continue;
    if (all_on(sample_surface(s), [&](const Vec3& p) { return std::abs(norm(p) - R_far) < tol; })) farfield.push_back(s);
    else walls.push_back(s);
  }
  physical(3, {outer.front()}, std::string(body_zone_name));
  for (std::size_t i = 0; i < r.rotors.size(); ++i) physical(3, {zone_of_rotor[i]}, rotor_zone_name(r.rotors[i].name));
  physical(2, farfield, std::string(farfield_name));
  if (body != -1) name_body_walls(walls, airframe.parts);
  else if (!walls.empty()) throw GeometryError("unexpected wall surfaces in the body zone");

  // A cylinder side only one element tall leaves Gmsh 4.8's surface mesher projecting NaN
  // points (heap corruption followed): its seam gets at least 2 segments.
  for (std::size_t i = 0; i < r.rotors.size(); ++i) {
    const double height = 2.0 * r.rotors[i].zone_half_height_m;
    const int segments = std::max(2, static_cast<int>(std::ceil(height / r.sizes.interface_m)));
    gmsh::vectorpair edges, surfs;
    gmsh::model::getBoundary({{3, zone_of_rotor[i]}}, surfs, false, false, false);
    gmsh::model::getBoundary(surfs, edges, false, false, false);
    std::set<int> done;
    for (const auto& [dim, tag] : edges) {
      const int c = std::abs(tag);
      if (dim != 1 || !done.insert(c).second) continue;
      double xmin, ymin, zmin, xmax, ymax, zmax;
      gmsh::model::getBoundingBox(1, c, xmin, ymin, zmin, xmax, ymax, zmax);
      // A straight seam's box has the seam as its diagonal; the circles' boxes are far larger.
      const double diag = std::hypot(xmax - xmin, ymax - ymin, zmax - zmin);
      if (std::abs(diag - height) < 1e-3 * height) gmsh::model::mesh::setTransfiniteCurve(c, segments + 1);
    }
  }

  // interface_m on the cylinders; inside them the distance to a cap is at most the half
  // height, so the disk is resolved at about interface_m throughout.
  std::vector<double> fields{static_cast<double>(
      threshold_field(std::vector<int>(cylinder_faces.begin(), cylinder_faces.end()), r.sizes.interface_m, r.sizes))};
  if (!walls.empty()) fields.push_back(threshold_field(walls, r.sizes.body_m, r.sizes));
  set_background(fields);
}

}  // namespace flightsim::meshgen::detail
