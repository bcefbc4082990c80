// SPDX-License-Identifier: MIT
#include "meshgen/airframe_parts.hpp"

#include "meshgen/model_tools.hpp"
#include "meshgen/naming.hpp"

#include <algorithm>
#include <cmath>

namespace flightsim::meshgen {

bool on_capsule(const Vec3& p, const Vec3& a, const Vec3& b, double r, double tol) {
  const Vec3 ab = b - a;
  const double len2 = dot(ab, ab);
  const double s = len2 > 0.0 ? std::clamp(dot(p - a, ab) / len2, 0.0, 1.0) : 0.0;
  return std::abs(norm(p - (a + s * ab)) - r) < tol;
}

bool on_ellipsoid(const Vec3& p, const Vec3& c, const Vec3& s, double tol) {
  const Vec3 d = p - c;
  const double f = std::sqrt(d.x * d.x / (s.x * s.x) + d.y * d.y / (s.y * s.y) + d.z * d.z / (s.z * s.z));
  return std::abs(f - 1.0) * std::min({s.x, s.y, s.z}) < tol;
}

bool in_box(const Vec3& p, const Vec3& lo, const Vec3& hi, double tol) {
  for (int i = 0; i < 3; ++i)
    if (p[i] < lo[i] - tol || p[i] > hi[i] + tol) return false;
  return true;
}

std::string part_of(const std::vector<Vec3>& samples, const AirframeParts& parts) {
  std::vector<int> votes(parts.size(), 0);
  for (const Vec3& p : samples)
    for (std::size_t k = 0; k < parts.size(); ++k)
      if (parts[k].holds(p)) {
        ++votes[k];
        break;
      }
  const auto best = std::max_element(votes.begin(), votes.end());
  return best == votes.end() || *best == 0 ? std::string() : parts[best - votes.begin()].name;
}

std::map<std::string, std::vector<int>> walls_by_part(const std::vector<int>& walls, const AirframeParts& parts) {
  std::map<std::string, std::vector<int>> out;
  for (const int s : walls) out[part_of(detail::sample_surface(s), parts)].push_back(s);
  return out;
}

void name_body_walls(const std::vector<int>& walls, const AirframeParts& parts) {
  for (const auto& [part, surfaces] : walls_by_part(walls, parts))
    detail::physical(2, surfaces, part.empty() ? std::string(body_wall_name) : std::string(body_wall_name) + "_" + part);
}

}  // namespace flightsim::meshgen
