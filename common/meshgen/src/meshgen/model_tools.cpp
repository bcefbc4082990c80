// SPDX-License-Identifier: MIT
#include "meshgen/model_tools.hpp"

#include "meshgen/geometry_error.hpp"

#include <gmsh.h>

#include <algorithm>
#include <cmath>

namespace flightsim::meshgen::detail {

std::vector<Vec3> sample_surface(int tag) {
  std::vector<double> lo, hi;
  gmsh::model::getParametrizationBounds(2, tag, lo, hi);
  std::vector<double> uv;
  for (const double a : {0.2, 0.5, 0.8})
    for (const double b : {0.2, 0.5, 0.8}) uv.push_back(lo[0] + a * (hi[0] - lo[0])), uv.push_back(lo[1] + b * (hi[1] - lo[1]));
  std::vector<double> xyz;
  gmsh::model::getValue(2, tag, uv, xyz);
  std::vector<Vec3> pts;
  for (std::size_t i = 0; i + 2 < xyz.size(); i += 3) pts.push_back({xyz[i], xyz[i + 1], xyz[i + 2]});
  return pts;
}

bool on_zone_boundary(const RotorZoneSpec& z, const Vec3& p, double tol) {
  const Vec3 d = p - z.hub_m;
  const double ax = dot(d, z.axis), rad = norm(d - ax * z.axis);
  const bool side = std::abs(rad - z.zone_radius_m) < tol && std::abs(ax) < z.zone_half_height_m + tol;
  const bool cap = std::abs(std::abs(ax) - z.zone_half_height_m) < tol && rad < z.zone_radius_m + tol;
  return side || cap;
}

bool on_tilt_boundary(const TiltZoneSpec& t, const Vec3& p, double tol) {
  const Vec3 d = p - t.pivot_m;
  const double s = dot(d, t.axis), rad = norm(d - s * t.axis);
  const bool side = std::abs(rad - t.radius_m) < tol && s > t.s_min_m - tol && s < t.s_max_m + tol;
  const bool cap = (std::abs(s - t.s_min_m) < tol || std::abs(s - t.s_max_m) < tol) && rad < t.radius_m + tol;
  return side || cap;
}

bool on_pitch_boundary(const RotorZoneSpec& z, int k, const Vec3& p, double tol) {
  const Vec3 e = blade_radial(z.frame(), z.blade, k), d = p - z.hub_m;
  const double s = dot(d, e), rad = norm(d - s * e);
  const PitchZoneSpec& c = *z.pitch;
  const bool side = std::abs(rad - c.radius_m) < tol && s > c.s_min_m - tol && s < c.s_max_m + tol;
  const bool cap = (std::abs(s - c.s_min_m) < tol || std::abs(s - c.s_max_m) < tol) && rad < c.radius_m + tol;
  return side || cap;
}

std::vector<int> boundary_surfaces(int volume) {
  gmsh::vectorpair out;
  gmsh::model::getBoundary({{3, volume}}, out, false, false, false);
  std::vector<int> s;
  for (const auto& [dim, tag] : out)
    if (dim == 2) s.push_back(std::abs(tag));
  std::sort(s.begin(), s.end());
  s.erase(std::unique(s.begin(), s.end()), s.end());
  return s;
}

std::vector<ElementBlock> group_elements(int dim, int tag) {
  std::vector<ElementBlock> blocks;
  std::vector<int> ents;
  gmsh::model::getEntitiesForPhysicalGroup(dim, tag, ents);
  for (const int e : ents) {
    std::vector<int> types;
    std::vector<std::vector<std::size_t>> etags, enodes;
    gmsh::model::mesh::getElements(types, etags, enodes, dim, e);
    for (std::size_t t = 0; t < types.size(); ++t)
      blocks.push_back({types[t], std::move(etags[t]), std::move(enodes[t])});
  }
  return blocks;
}

void physical(int dim, const std::vector<int>& tags, const std::string& name) {
  if (tags.empty()) throw GeometryError("no entity for physical group '" + name + "'");
  const int g = gmsh::model::addPhysicalGroup(dim, tags);
  gmsh::model::setPhysicalName(dim, g, name);
}

int threshold_field(const std::vector<int>& surfaces, double h0, const MeshSizes& s) {
  const int d = gmsh::model::mesh::field::add("Distance");
  std::vector<double> list(surfaces.begin(), surfaces.end());
  gmsh::model::mesh::field::setNumbers(d, "SurfacesList", list);
  gmsh::model::mesh::field::setNumber(d, "NumPointsPerCurve", 80);
  const int t = gmsh::model::mesh::field::add("Threshold");
  gmsh::model::mesh::field::setNumber(t, "InField", d);
  gmsh::model::mesh::field::setNumber(t, "SizeMin", h0);
  gmsh::model::mesh::field::setNumber(t, "SizeMax", s.far_m);
  gmsh::model::mesh::field::setNumber(t, "DistMin", 0.0);
  gmsh::model::mesh::field::setNumber(t, "DistMax", std::max(1e-9, (s.far_m - h0) / s.growth));
  return t;
}

void set_background(const std::vector<double>& fields) {
  const int min_field = gmsh::model::mesh::field::add("Min");
  gmsh::model::mesh::field::setNumbers(min_field, "FieldsList", fields);
  gmsh::model::mesh::field::setAsBackgroundMesh(min_field);
}

}  // namespace flightsim::meshgen::detail
