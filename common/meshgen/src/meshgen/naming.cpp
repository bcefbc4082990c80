// SPDX-License-Identifier: MIT
#include "meshgen/naming.hpp"

namespace flightsim::meshgen {

namespace {
bool starts(std::string_view s, std::string_view p) { return s.substr(0, p.size()) == p; }
bool ends(std::string_view s, std::string_view p) { return s.size() >= p.size() && s.substr(s.size() - p.size()) == p; }
// Appended piecewise: GCC 12 warns falsely (-Wrestrict) on "literal" + std::string.
std::string joined(std::string_view a, std::string_view b, std::string_view c = {}) {
  std::string s;
  s.reserve(a.size() + b.size() + c.size());
  s.append(a).append(b).append(c);
  return s;
}
}  // namespace

std::string rotor_zone_name(std::string_view rotor) { return joined("rotor_", rotor); }
std::string tilt_zone_name(std::string_view rotor) { return joined("tilt_", rotor); }
std::string rotor_wall_name(std::string_view rotor) { return joined("wall_", rotor); }
std::string interface_inner_name(std::string_view rotor) { return joined("interface_", rotor, "_inner"); }
std::string interface_outer_name(std::string_view rotor) { return joined("interface_", rotor, "_outer"); }

GroupName parse_surface_group(std::string_view name) {
  if (starts(name, farfield_name)) return {GroupRole::farfield, {}};
  if (starts(name, body_wall_name)) return {GroupRole::body_wall, {}};
  if (starts(name, "wall_") && name.size() > 5) return {GroupRole::rotor_wall, std::string(name.substr(5))};
  if (starts(name, "interface_")) {
    const std::string_view rest = name.substr(10);
    if (ends(rest, "_inner") && rest.size() > 6) return {GroupRole::interface_inner, std::string(rest.substr(0, rest.size() - 6))};
    if (ends(rest, "_outer") && rest.size() > 6) return {GroupRole::interface_outer, std::string(rest.substr(0, rest.size() - 6))};
  }
  return {GroupRole::unknown, {}};
}

std::optional<std::string> rotor_of_zone(std::string_view name) {
  if (starts(name, "rotor_") && name.size() > 6) return std::string(name.substr(6));
  return std::nullopt;
}

std::optional<std::string> tilting_rotor_of_zone(std::string_view name) {
  if (starts(name, "tilt_") && name.size() > 5) return std::string(name.substr(5));
  return std::nullopt;
}

}  // namespace flightsim::meshgen
