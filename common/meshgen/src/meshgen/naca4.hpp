// SPDX-License-Identifier: MIT
#pragma once
// NACA 4-digit sections (Abbott & von Doenhoff, "Theory of Wing Sections", §6.4), with the
// closed trailing edge variant (a4 = -0.1036) so that a blade surface has no base face.
#include <string_view>
#include <vector>

namespace flightsim::meshgen {

struct Naca4 {
  double camber = 0.0;      // m: maximum camber / chord (first digit / 100)
  double camber_pos = 0.0;  // p: its chordwise position / chord (second digit / 10)
  double thickness = 0.12;  // t: maximum thickness / chord (last two digits / 100)

  bool operator==(const Naca4&) const = default;
};

struct SectionPoint {
  double x, y;  // fractions of the chord: x from the leading edge, y towards the upper side
};

// "naca0012", "NACA 2412" or "2412". Throws GeometryError for anything else.
[[nodiscard]] Naca4 parse_naca4(std::string_view name);

// Half thickness y_t(x) / chord: 5 t (0.2969 sqrt x - 0.1260 x - 0.3516 x² + 0.2843 x³ - 0.1036 x⁴).
[[nodiscard]] double naca4_half_thickness(double t, double x) noexcept;

// Upper and lower surfaces from the leading edge (x = 0) to the trailing edge (x = 1), n points
// each, cosine-spaced so that the leading-edge curvature is resolved; both start at (0, 0)
// and end at (1, 0) exactly.
[[nodiscard]] std::vector<SectionPoint> naca4_surface(const Naca4& s, int n, bool upper);

// Section area / chord² by the trapezoid rule on n-point surfaces (2 ∫ y_t dx = 0.68088 t for
// a symmetric section, closed trailing edge).
[[nodiscard]] double naca4_area(const Naca4& s, int n = 4000);

}  // namespace flightsim::meshgen
