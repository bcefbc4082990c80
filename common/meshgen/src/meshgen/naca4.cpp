// SPDX-License-Identifier: MIT
#include "meshgen/naca4.hpp"

#include "meshgen/geometry_error.hpp"

#include <cctype>
#include <cmath>
#include <numbers>
#include <string>

namespace flightsim::meshgen {

Naca4 parse_naca4(std::string_view name) {
  std::string s;
  for (const char c : name)
    if (c != ' ' && c != '-' && c != '_') s.push_back(static_cast<char>(std::tolower(static_cast<unsigned char>(c))));
  if (s.rfind("naca", 0) == 0) s.erase(0, 4);
  const bool digits = s.size() == 4 && std::isdigit(static_cast<unsigned char>(s[0])) &&
                      std::isdigit(static_cast<unsigned char>(s[1])) && std::isdigit(static_cast<unsigned char>(s[2])) &&
                      std::isdigit(static_cast<unsigned char>(s[3]));
  if (!digits) throw GeometryError("airfoil '" + std::string(name) + "' is not a NACA 4-digit section (e.g. naca0012)");
  Naca4 a{.camber = (s[0] - '0') / 100.0, .camber_pos = (s[1] - '0') / 10.0, .thickness = std::stoi(s.substr(2)) / 100.0};
  if (a.thickness <= 0.0) throw GeometryError("airfoil '" + std::string(name) + "' has zero thickness");
  if (a.camber > 0.0 && (a.camber_pos <= 0.0 || a.camber_pos >= 1.0))
    throw GeometryError("airfoil '" + std::string(name) + "': cambered sections need a camber position 1..9");
  return a;
}

double naca4_half_thickness(double t, double x) noexcept {
  return 5.0 * t * (0.2969 * std::sqrt(x) - 0.1260 * x - 0.3516 * x * x + 0.2843 * x * x * x - 0.1036 * x * x * x * x);
}

std::vector<SectionPoint> naca4_surface(const Naca4& s, int n, bool upper) {
  std::vector<SectionPoint> pts;
  pts.reserve(static_cast<std::size_t>(n));
  const double m = s.camber, p = s.camber_pos, sign = upper ? 1.0 : -1.0;
  for (int i = 0; i < n; ++i) {
    const double x = 0.5 * (1.0 - std::cos(std::numbers::pi * i / (n - 1)));
    double yc = 0.0, dyc = 0.0;  // mean line and its slope
    if (m > 0.0) {
      if (x < p) {
        yc = m / (p * p) * (2.0 * p * x - x * x);
        dyc = 2.0 * m / (p * p) * (p - x);
      } else {
        yc = m / ((1.0 - p) * (1.0 - p)) * (1.0 - 2.0 * p + 2.0 * p * x - x * x);
        dyc = 2.0 * m / ((1.0 - p) * (1.0 - p)) * (p - x);
      }
    }
    const double yt = naca4_half_thickness(s.thickness, x), th = std::atan(dyc);
    pts.push_back({x - sign * yt * std::sin(th), yc + sign * yt * std::cos(th)});
  }
  pts.front() = {0.0, 0.0};  // exact end points: the two surfaces share them
  pts.back() = {1.0, 0.0};
  return pts;
}

double naca4_area(const Naca4& s, int n) {
  // Shoelace over the closed polygon: upper from TE to LE, lower from LE to TE.
  const auto up = naca4_surface(s, n, true), lo = naca4_surface(s, n, false);
  double a = 0.0;
  auto edge = [&a](const SectionPoint& p, const SectionPoint& q) { a += p.x * q.y - q.x * p.y; };
  for (int i = n - 1; i > 0; --i) edge(up[i], up[i - 1]);
  for (int i = 0; i + 1 < n; ++i) edge(lo[i], lo[i + 1]);
  return 0.5 * std::abs(a);
}

}  // namespace flightsim::meshgen
