// SPDX-License-Identifier: MIT
#pragma once
// The physical-group naming contract of a flightsim mesh (generated or a user's own .msh),
// written once: meshgen writes these names and the solver reads them. Header-only.
//
//   3-D groups (zones)   body                 the aircraft's zone (fixed to the body axes), exactly one
//                        rotor_<R>            the zone of rotor <R>, turning about the rotor's axis
//                        tilt_<R>             optional: rotor <R>'s nacelle, turning about its tilt
//                                             axis and holding rotor_<R> (zone tree body -> tilt -> spin)
//                        pitch_<R>_<k>        optional: blade k of rotor <R> (k = 0..N-1, at azimuth
//                                             2 pi k / N of blade_axes.hpp) in a cylinder about its
//                                             pitch axis, turning by the blade's pitch inside rotor_<R>
//                                             (zone tree body -> tilt -> spin -> pitch)
//   2-D groups (faces)   farfield*            far-field boundary (in `body`)
//                        wall_body*           aircraft surface (in `body`); meshgen names it by part,
//                                             wall_body_<part> (wall_body_wing, wall_body_cabin, ...)
//                        wall_<R>*            blades and hub of rotor <R> (in `rotor_<R>`)
//                        interface_<R>_inner  rotor zone side of the sliding interface (in `rotor_<R>`)
//                        interface_<R>_outer  parent zone side of the same surface (in `body`, or in
//                                             `tilt_<R>` when the rotor tilts)
//                        interface_tilt_<R>_inner / _outer  the tilt zone's interface (in `tilt_<R>` / `body`)
//                        interface_pitch_<R>_<k>_inner / _outer  a pitch zone's interface (in
//                                             `pitch_<R>_<k>` / `rotor_<R>`); that blade's walls are
//                                             wall_<R>_blade<k> (in `pitch_<R>_<k>`)
// <R> is the rotor's name from the aircraft file (FLU, left, ...). The two interface groups of
// a rotor cover the same surface of revolution (cylinder side and both caps) but are meshed
// independently: no node is shared between zones. Every boundary face of a zone is in exactly
// one 2-D group; the solver's reader takes the boundary kind from the prefix (wall, farfield,
// interface) and the zone of a face from the cells it bounds.
#include <optional>
#include <string>
#include <string_view>

namespace flightsim::mesh_naming {

inline constexpr std::string_view body_zone_name = "body";
inline constexpr std::string_view farfield_name = "farfield";
inline constexpr std::string_view body_wall_name = "wall_body";
// The boundary kind of a 2-D group is its name's prefix.
inline constexpr std::string_view wall_prefix = "wall";
inline constexpr std::string_view interface_prefix = "interface";

namespace detail {
inline bool starts(std::string_view s, std::string_view p) { return s.substr(0, p.size()) == p; }
inline bool ends(std::string_view s, std::string_view p) { return s.size() >= p.size() && s.substr(s.size() - p.size()) == p; }
// Appended piecewise: GCC 12 warns falsely (-Wrestrict) on "literal" + std::string.
inline std::string joined(std::string_view a, std::string_view b, std::string_view c = {}) {
  std::string s;
  s.reserve(a.size() + b.size() + c.size());
  s.append(a).append(b).append(c);
  return s;
}
}  // namespace detail

[[nodiscard]] inline std::string rotor_zone_name(std::string_view rotor) { return detail::joined("rotor_", rotor); }
// tilt_<R>, also its interfaces' infix (interface_tilt_<R>_inner).
[[nodiscard]] inline std::string tilt_zone_name(std::string_view rotor) { return detail::joined("tilt_", rotor); }
// pitch_<R>_<k>, also its interfaces' infix (interface_pitch_<R>_<k>_inner).
[[nodiscard]] inline std::string pitch_zone_name(std::string_view rotor, int blade) {
  return detail::joined("pitch_", rotor, detail::joined("_", std::to_string(blade)));
}
// The walls of blade k in its pitch zone (a rotor wall: is_rotor_wall holds).
[[nodiscard]] inline std::string pitched_blade_wall_name(std::string_view rotor, int blade) {
  return detail::joined("wall_", rotor, detail::joined("_blade", std::to_string(blade)));
}
[[nodiscard]] inline std::string rotor_wall_name(std::string_view rotor) { return detail::joined("wall_", rotor); }
[[nodiscard]] inline std::string interface_inner_name(std::string_view rotor) {
  return detail::joined("interface_", rotor, "_inner");
}
[[nodiscard]] inline std::string interface_outer_name(std::string_view rotor) {
  return detail::joined("interface_", rotor, "_outer");
}

enum class GroupRole { farfield, body_wall, rotor_wall, interface_inner, interface_outer, unknown };

struct GroupName {
  GroupRole role = GroupRole::unknown;
  std::string rotor;  // for rotor_wall and interface_* (a tilt zone's interfaces: tilt_<R>)
};

// What a 2-D group name means under the contract.
[[nodiscard]] inline GroupName parse_surface_group(std::string_view name) {
  using detail::ends, detail::starts;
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

// A wall group of rotor R: wall_<R> or wall_<R>_..., not wall_<R>X of a rotor named R + X.
[[nodiscard]] inline bool is_rotor_wall(std::string_view group, std::string_view rotor) {
  const std::string prefix = rotor_wall_name(rotor);
  return detail::starts(group, prefix) && (group.size() == prefix.size() || group[prefix.size()] == '_');
}

// The rotor a 3-D group names ("rotor_<R>" -> R), nullopt for `body` or anything else.
[[nodiscard]] inline std::optional<std::string> rotor_of_zone(std::string_view name) {
  if (detail::starts(name, "rotor_") && name.size() > 6) return std::string(name.substr(6));
  return std::nullopt;
}
// The rotor whose nacelle a 3-D group is ("tilt_<R>" -> R), nullopt otherwise.
[[nodiscard]] inline std::optional<std::string> tilting_rotor_of_zone(std::string_view name) {
  if (detail::starts(name, "tilt_") && name.size() > 5) return std::string(name.substr(5));
  return std::nullopt;
}

// The rotor and blade of a pitch zone's 3-D group ("pitch_<R>_<k>" -> {R, k}), nullopt otherwise.
struct PitchedBlade {
  std::string rotor;
  int blade = 0;
};
[[nodiscard]] inline std::optional<PitchedBlade> pitched_blade_of_zone(std::string_view name) {
  if (!detail::starts(name, "pitch_")) return std::nullopt;
  const std::string_view rest = name.substr(6);
  const std::size_t cut = rest.rfind('_');
  if (cut == std::string_view::npos || cut == 0 || cut + 1 == rest.size()) return std::nullopt;
  int k = 0;
  for (const char c : rest.substr(cut + 1)) {
    if (c < '0' || c > '9' || k > 9999) return std::nullopt;
    k = 10 * k + (c - '0');
  }
  return PitchedBlade{std::string(rest.substr(0, cut)), k};
}

}  // namespace flightsim::mesh_naming
