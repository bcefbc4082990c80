// SPDX-License-Identifier: MIT
#include "meshgen/occ_rotor.hpp"

#include "meshgen/geometry_error.hpp"

#include <gmsh.h>

#include <algorithm>
#include <cmath>
#include <string>

namespace flightsim::meshgen {

namespace {

constexpr int points_per_surface = 31;  // cosine-spaced, so 1.6 % chord at the leading edge

int add_section_wire(const RotorZoneSpec& z, const RotorFrame& f, int k, double r) {
  const auto upper = naca4_surface(z.blade.section, points_per_surface, true);
  const auto lower = naca4_surface(z.blade.section, points_per_surface, false);
  auto point = [&](SectionPoint p) {
    const Vec3 q = blade_point(f, z.blade, k, r, p);
    return gmsh::model::occ::addPoint(q[0], q[1], q[2]);
  };
  const int le = point(upper.front()), te = point(upper.back());
  std::vector<int> up{le}, lo{le};
  for (std::size_t i = 1; i + 1 < upper.size(); ++i) up.push_back(point(upper[i]));
  for (std::size_t i = 1; i + 1 < lower.size(); ++i) lo.push_back(point(lower[i]));
  up.push_back(te);
  lo.push_back(te);
  std::reverse(lo.begin(), lo.end());  // the wire runs LE -> TE on top, TE -> LE below
  const int c_up = gmsh::model::occ::addSpline(up), c_lo = gmsh::model::occ::addSpline(lo);
  return gmsh::model::occ::addWire({c_up, c_lo});
}

}  // namespace

int add_blade(const RotorZoneSpec& z, int k) {
  const RotorFrame f = z.frame();
  const BladeSpec& b = z.blade;
  // Sections every ≤ 4° of twist and ≤ 20 % of the span (at least 6): the loft interpolates
  // them with B-splines, so chord and pitch stay linear to well below the mesh size.
  const double span = b.radius_m - z.blade_start_m;
  const double twist_total = std::abs(b.twist_rad) * span / (b.radius_m * (1.0 - b.root_cutout));
  const int n = std::max({6, static_cast<int>(std::ceil(twist_total / (4.0 * M_PI / 180.0))) + 1, 6});
  std::vector<int> wires;
  for (int i = 0; i < n; ++i) wires.push_back(add_section_wire(z, f, k, z.blade_start_m + span * i / (n - 1)));
  gmsh::vectorpair out;
  gmsh::model::occ::addThruSections(wires, out, -1, true, false);
  for (const auto& [dim, tag] : out)
    if (dim == 3) return tag;
  throw GeometryError("rotor '" + z.name + "': the blade loft produced no solid");
}

int add_zone_cylinder(const RotorZoneSpec& z) {
  const Vec3 base = z.hub_m - z.zone_half_height_m * z.axis, h = (2.0 * z.zone_half_height_m) * z.axis;
  return gmsh::model::occ::addCylinder(base[0], base[1], base[2], h[0], h[1], h[2], z.zone_radius_m);
}

int add_tilt_cylinder(const TiltZoneSpec& t) {
  const Vec3 base = t.pivot_m + t.s_min_m * t.axis, h = (t.s_max_m - t.s_min_m) * t.axis;
  return gmsh::model::occ::addCylinder(base[0], base[1], base[2], h[0], h[1], h[2], t.radius_m);
}

int add_pitch_cylinder(const RotorZoneSpec& z, int k) {
  const Vec3 e = blade_radial(z.frame(), z.blade, k);
  const Vec3 base = z.hub_m + z.pitch->s_min_m * e, h = (z.pitch->s_max_m - z.pitch->s_min_m) * e;
  return gmsh::model::occ::addCylinder(base[0], base[1], base[2], h[0], h[1], h[2], z.pitch->radius_m);
}

namespace {

// The single volume a cut left, or GeometryError naming `what`.
int only_volume(const gmsh::vectorpair& out, const std::string& what) {
  int volume = -1;
  for (const auto& [dim, tag] : out)
    if (dim == 3) {
      if (volume != -1) throw GeometryError(what + " splits into several volumes");
      volume = tag;
    }
  if (volume == -1) throw GeometryError(what + " is empty after the cut");
  return volume;
}

}  // namespace

int add_pitch_zone(const RotorZoneSpec& z, int k) {
  namespace occ = gmsh::model::occ;
  const int cylinder = add_pitch_cylinder(z, k), blade = add_blade(z, k);
  gmsh::vectorpair out;
  std::vector<gmsh::vectorpair> map;
  occ::cut({{3, cylinder}}, {{3, blade}}, out, map);
  occ::synchronize();
  return only_volume(out, "rotor '" + z.name + "': the pitch zone of blade " + std::to_string(k));
}

int add_rotor_zone(const RotorZoneSpec& z, int layers) {
  namespace occ = gmsh::model::occ;
  if (!z.resolved) {
    // A disk in the xy plane turned onto the axis and moved to the lower cap, then extruded:
    // the zone's mesh is layers of prisms on the cap's triangles.
    const int disk = occ::addDisk(0.0, 0.0, 0.0, z.zone_radius_m, z.zone_radius_m);
    const Vec3 zhat{0.0, 0.0, 1.0}, rot = cross(zhat, z.axis);
    const double s = norm(rot), c = dot(zhat, z.axis);
    if (s > 1e-14) occ::rotate({{2, disk}}, 0, 0, 0, rot[0], rot[1], rot[2], std::atan2(s, c));
    else if (c < 0.0) occ::rotate({{2, disk}}, 0, 0, 0, 1, 0, 0, M_PI);
    const Vec3 base = z.hub_m - z.zone_half_height_m * z.axis, h = (2.0 * z.zone_half_height_m) * z.axis;
    occ::translate({{2, disk}}, base[0], base[1], base[2]);
    gmsh::vectorpair out;
    occ::extrude({{2, disk}}, h[0], h[1], h[2], out, {std::max(1, layers)}, {}, true);
    occ::synchronize();
    for (const auto& [dim, tag] : out)
      if (dim == 3) return tag;
    throw GeometryError("rotor '" + z.name + "': the disk extrusion produced no volume");
  }
  const int cylinder = add_zone_cylinder(z);
  gmsh::vectorpair tools;
  for (int k = 0; k < z.blade.blades; ++k) tools.emplace_back(3, z.pitch ? add_pitch_cylinder(z, k) : add_blade(z, k));
  if (z.hub_radius_m > 0.0 && !z.pitch) {
    const Vec3 base = z.hub_m - z.hub_half_height_m * z.axis, h = (2.0 * z.hub_half_height_m) * z.axis;
    tools.emplace_back(3, occ::addCylinder(base[0], base[1], base[2], h[0], h[1], h[2], z.hub_radius_m));
  }
  gmsh::vectorpair out;
  std::vector<gmsh::vectorpair> map;
  occ::cut({{3, cylinder}}, tools, out, map);
  occ::synchronize();
  return only_volume(out, "rotor '" + z.name + "': the zone");
}

}  // namespace flightsim::meshgen
