// SPDX-License-Identifier: MIT
#pragma once
// The parts of an airframe (fuselage, wing, nacelles, ...), told apart on its fused surface so
// that the body's wall groups are named by part (wall_body_<part>) and the solver reports each
// part's load (a wing's download, a fuselage's drag) besides the whole aircraft's. The body
// builders know where they put each primitive; after the fuse a surface carries no history,
// so each part is a test "this point lies on my primitive", first match wins.
#include "geometry/vec3.hpp"

#include <functional>
#include <map>
#include <string>
#include <vector>

namespace flightsim::meshgen {

struct AirframePart {
  std::string name;                        // no spaces: becomes wall_body_<name>
  std::function<bool(const Vec3&)> holds;  // the point lies on this part's primitive
};
using AirframeParts = std::vector<AirframePart>;

// On the surface of the capsule around segment a-b of radius r (a rod with round ends), to tol.
[[nodiscard]] bool on_capsule(const Vec3& p, const Vec3& a, const Vec3& b, double r, double tol);
// On the ellipsoid of centre c and semi-axes s (along x, y, z), to tol (relative to the smallest).
[[nodiscard]] bool on_ellipsoid(const Vec3& p, const Vec3& c, const Vec3& s, double tol);
// Inside the axis-aligned box [lo, hi] grown by tol.
[[nodiscard]] bool in_box(const Vec3& p, const Vec3& lo, const Vec3& hi, double tol);

// The part most of a surface's sample points lie on; "" when no part holds any.
[[nodiscard]] std::string part_of(const std::vector<Vec3>& samples, const AirframeParts& parts);

// The wall surfaces by part name ("" for those no part holds), each surface once.
[[nodiscard]] std::map<std::string, std::vector<int>> walls_by_part(const std::vector<int>& walls,
                                                                    const AirframeParts& parts);

// The physical groups wall_body_<part> of the body zone's wall surfaces (wall_body for those
// no part holds).
void name_body_walls(const std::vector<int>& walls, const AirframeParts& parts);

}  // namespace flightsim::meshgen
