// SPDX-License-Identifier: MIT
#include "meshgen/occ_body.hpp"

#include "meshgen/geometry_error.hpp"
#include "meshgen/naca4.hpp"

#include <gmsh.h>

#include <algorithm>
#include <cmath>

namespace flightsim::meshgen {

namespace occ = gmsh::model::occ;

namespace {

int single_volume(const gmsh::vectorpair& out, const char* what) {
  int v = -1;
  for (const auto& [dim, tag] : out)
    if (dim == 3) {
      if (v != -1) throw GeometryError(std::string(what) + ": the parts do not fuse into one solid");
      v = tag;
    }
  if (v == -1) throw GeometryError(std::string(what) + ": no solid");
  return v;
}

int fuse_all(const std::vector<int>& parts, const char* what) {
  if (parts.size() == 1) return parts.front();
  gmsh::vectorpair tools, out;
  for (std::size_t i = 1; i < parts.size(); ++i) tools.emplace_back(3, parts[i]);
  std::vector<gmsh::vectorpair> map;
  occ::fuse({{3, parts.front()}}, tools, out, map);
  occ::synchronize();
  return single_volume(out, what);
}

int add_rod(const Vec3& a, const Vec3& b, double radius) {
  const Vec3 d = b - a;
  return occ::addCylinder(a[0], a[1], a[2], d[0], d[1], d[2], radius);
}

// A straight wing or tail surface: NACA section of chord c in the plane normal to `span_dir`
// (leading edge at le, chord along -x, thickness along `up`), extruded by `span` along span_dir.
int add_straight_wing(const Vec3& le, double chord, double thickness, const Vec3& up, const Vec3& span_dir,
                      double span) {
  const Naca4 section{.camber = 0.0, .camber_pos = 0.0, .thickness = thickness};
  std::vector<int> up_pts, lo_pts;
  const auto upper = naca4_surface(section, 25, true), lower = naca4_surface(section, 25, false);
  auto point = [&](SectionPoint p) {
    const Vec3 q = le + Vec3{-chord * p.x, 0.0, 0.0} + (chord * p.y) * up;
    return occ::addPoint(q[0], q[1], q[2]);
  };
  const int lead = point(upper.front()), trail = point(upper.back());
  up_pts.push_back(lead), lo_pts.push_back(lead);
  for (std::size_t i = 1; i + 1 < upper.size(); ++i) up_pts.push_back(point(upper[i])), lo_pts.push_back(point(lower[i]));
  up_pts.push_back(trail), lo_pts.push_back(trail);
  std::reverse(lo_pts.begin(), lo_pts.end());
  const int loop = occ::addCurveLoop({occ::addSpline(up_pts), occ::addSpline(lo_pts)});
  const int face = occ::addPlaneSurface({loop});
  gmsh::vectorpair out;
  const Vec3 d = span * span_dir;
  occ::extrude({{2, face}}, d[0], d[1], d[2], out);
  for (const auto& [dim, tag] : out)
    if (dim == 3) return tag;
  throw GeometryError("wing extrusion produced no solid");
}

}  // namespace

Airframe add_multicopter_body(const MeshRequest& r) {
  // Rotor axes must be vertical: the cabin and arms are laid out in the x-z plane.
  double zone_bottom = 1e300;
  for (const RotorZoneSpec& z : r.rotors) {
    if (std::abs(z.axis[1]) < 1.0 - 1e-9)
      throw GeometryError("multicopter body: rotor '" + z.name + "' axis is not vertical (body y)");
    zone_bottom = std::min(zone_bottom, z.hub_m[1] - z.zone_half_height_m);
  }
  const double lx = 0.6 * r.size_m[0], lz = 0.3 * r.size_m[2];
  const double clearance = 0.05 * r.size_m[1];
  const double top = zone_bottom - clearance, bottom = -0.5 * r.size_m[1];
  if (top - bottom < 0.2 * r.size_m[1]) throw GeometryError("multicopter body: rotors sit too low for a cabin");
  std::vector<int> parts;
  const int cabin = occ::addBox(-0.5 * lx, bottom, -0.5 * lz, lx, top - bottom, lz);
  occ::synchronize();
  gmsh::vectorpair faces, edges, filleted;
  gmsh::model::getBoundary({{3, cabin}}, faces, false, false, false);
  gmsh::model::getBoundary(faces, edges, false, false, false);
  std::vector<int> curves;
  for (const auto& [dim, tag] : edges)
    if (dim == 1) curves.push_back(std::abs(tag));
  std::sort(curves.begin(), curves.end());
  curves.erase(std::unique(curves.begin(), curves.end()), curves.end());
  occ::fillet({cabin}, curves, {0.12 * std::min(lz, top - bottom)}, filleted, true);
  parts.push_back(single_volume(filleted, "multicopter cabin fillet"));

  // One arm per distinct axis (a coaxial pair shares one), in the middle of the pair's gap.
  struct Axis { double x, z, y_arm, gap; };
  std::vector<Axis> axes;
  for (const RotorZoneSpec& z : r.rotors) {
    auto it = std::find_if(axes.begin(), axes.end(), [&](const Axis& a) {
      return std::hypot(a.x - z.hub_m[0], a.z - z.hub_m[2]) < 1e-6 * r.reference_length_m;
    });
    if (it == axes.end()) {
      axes.push_back({z.hub_m[0], z.hub_m[2], z.hub_m[1] - z.zone_half_height_m - 0.3 * z.zone_half_height_m,
                      0.4 * z.zone_half_height_m});
      continue;
    }
    // Second rotor of the pair: the arm runs midway between the two zones.
    const RotorZoneSpec& other = *std::find_if(r.rotors.begin(), r.rotors.end(), [&](const RotorZoneSpec& o) {
      return &o != &z && std::hypot(o.hub_m[0] - z.hub_m[0], o.hub_m[2] - z.hub_m[2]) < 1e-6 * r.reference_length_m;
    });
    const RotorZoneSpec& lo = other.hub_m[1] < z.hub_m[1] ? other : z;
    const RotorZoneSpec& hi = other.hub_m[1] < z.hub_m[1] ? z : other;
    const double y0 = lo.hub_m[1] + lo.zone_half_height_m, y1 = hi.hub_m[1] - hi.zone_half_height_m;
    it->y_arm = 0.5 * (y0 + y1);
    it->gap = y1 - y0;
  }
  double y_pylon = top;
  for (const Axis& a : axes) y_pylon = std::max(y_pylon, a.y_arm);
  const double pylon_r = 0.15 * lz;
  const Vec3 pylon_foot{0.0, top - 0.2 * (top - bottom), 0.0}, pylon_head{0.0, y_pylon, 0.0};
  parts.push_back(add_rod(pylon_foot, pylon_head, pylon_r));
  parts.push_back(occ::addSphere(0.0, y_pylon, 0.0, pylon_r));
  const double tol = 1e-3 * r.size_m[0];
  AirframeParts named;
  for (const Axis& a : axes) {
    const double arm_r = std::min(0.2 * a.gap, 0.01 * r.size_m[0]);
    const Vec3 root{0.0, a.y_arm, 0.0}, tip{a.x, a.y_arm, a.z};
    parts.push_back(add_rod(root, tip, arm_r));
    parts.push_back(occ::addSphere(a.x, a.y_arm, a.z, arm_r));
    if (a.y_arm < y_pylon - 1e-9) parts.push_back(add_rod(root, pylon_head, arm_r));
    named.push_back({"arms", [=](const Vec3& p) { return on_capsule(p, root, tip, arm_r, tol); }});
  }
  named.push_back({"pylon", [=](const Vec3& p) { return on_capsule(p, pylon_foot, pylon_head, pylon_r, tol); }});
  const Vec3 cabin_lo{-0.5 * lx, bottom, -0.5 * lz}, cabin_hi{0.5 * lx, top, 0.5 * lz};
  named.push_back({"cabin", [=](const Vec3& p) { return in_box(p, cabin_lo, cabin_hi, tol); }});
  return {fuse_all(parts, "multicopter body"), std::move(named)};
}

Airframe add_tiltrotor_body(const MeshRequest& r) {
  const double L = r.size_m[0];
  double zone_bottom = 1e300, hub_z = 0.0;
  for (const RotorZoneSpec& z : r.rotors) {
    zone_bottom = std::min(zone_bottom, dot(z.hub_m, {0, 1, 0}) - z.zone_half_height_m * std::abs(z.axis[1]) -
                                            z.zone_radius_m * std::sqrt(std::max(0.0, 1.0 - z.axis[1] * z.axis[1])));
    hub_z = std::max(hub_z, std::abs(z.hub_m[2]));
  }
  const double a = 0.5 * L, b = 0.085 * L, c = 0.075 * L;  // fuselage semi-axes
  const double nacelle_r = 0.035 * L, nacelle_top = zone_bottom - 0.1 * nacelle_r * 3.0;
  const double wing_chord = 0.13 * L, wing_t = 0.21, wing_y = nacelle_top - 1.0 * L * 0.075;
  const double y_f = wing_y - b;  // fuselage top reaches the wing's mid-thickness
  if (hub_z < c + nacelle_r) throw GeometryError("tiltrotor body: proprotors too close to the fuselage");
  std::vector<int> parts;
  const int fuselage = occ::addSphere(0.0, y_f, 0.0, 1.0);
  occ::dilate({{3, fuselage}}, 0.0, y_f, 0.0, a, b, c);
  parts.push_back(fuselage);
  // Wing: leading edge 40 % chord ahead of the hubs, from one nacelle axis to the other.
  const double x_hub = r.rotors.front().hub_m[0];
  parts.push_back(add_straight_wing({x_hub + 0.4 * wing_chord, wing_y, -hub_z}, wing_chord, wing_t, {0, 1, 0},
                                    {0, 0, 1}, 2.0 * hub_z));
  const double tol = 1e-3 * L;
  AirframeParts named;
  for (const RotorZoneSpec& z : r.rotors) {
    const double bottom = wing_y - 0.6 * wing_chord;
    const Vec3 foot{z.hub_m[0], bottom, z.hub_m[2]}, head{z.hub_m[0], nacelle_top - nacelle_r, z.hub_m[2]};
    parts.push_back(add_rod(foot, head, nacelle_r));
    parts.push_back(occ::addSphere(head[0], head[1], head[2], nacelle_r));
    parts.push_back(occ::addSphere(foot[0], foot[1], foot[2], nacelle_r));
    named.push_back({"nacelle_" + z.name, [=](const Vec3& p) { return on_capsule(p, foot, head, nacelle_r, tol); }});
  }
  named.push_back({"fuselage", [=](const Vec3& p) { return on_ellipsoid(p, {0.0, y_f, 0.0}, {a, b, c}, tol); }});
  const double wing_le = x_hub + 0.4 * wing_chord, half_t = 0.5 * wing_t * wing_chord;
  named.push_back({"wing", [=](const Vec3& p) {
                     return in_box(p, {wing_le - wing_chord, wing_y - half_t, -hub_z}, {wing_le, wing_y + half_t, hub_z}, tol);
                   }});
  // Tail: horizontal stabiliser through the tail cone, fins at its tips.
  const double x_tail = -0.8 * a, tail_chord = 0.085 * L, tail_span = 0.32 * L, fin_h = 0.14 * L;
  parts.push_back(add_straight_wing({x_tail + 0.5 * tail_chord, y_f + 0.3 * b, -0.5 * tail_span}, tail_chord, 0.12,
                                    {0, 1, 0}, {0, 0, 1}, tail_span));
  for (const double side : {-1.0, 1.0}) {
    const double zf = side * 0.5 * tail_span * 0.97;
    parts.push_back(add_straight_wing({x_tail + 0.5 * tail_chord, y_f + 0.3 * b - 0.3 * fin_h, zf}, tail_chord, 0.12,
                                      {0, 0, 1}, {0, 1, 0}, fin_h));
  }
  // The horizontal tail and both fins: everything aft of the fuselage's tail cone start.
  named.push_back({"tail", [=](const Vec3& p) { return p.x < x_tail + 0.5 * tail_chord + tol; }});
  occ::synchronize();
  return {fuse_all(parts, "tiltrotor body"), std::move(named)};
}

}  // namespace flightsim::meshgen
