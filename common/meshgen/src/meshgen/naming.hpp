// SPDX-License-Identifier: MIT
#pragma once
// The physical-group naming contract of a flightsim mesh (generated or a user's own .msh).
//
//   3-D groups (zones)   body                 the aircraft's zone (fixed to the body axes), exactly one
//                        rotor_<R>            the zone of rotor <R>, turning about the rotor's axis
//                        tilt_<R>             optional: rotor <R>'s nacelle, turning about its tilt
//                                             axis and holding rotor_<R> (zone tree body -> tilt -> spin)
//   2-D groups (faces)   farfield*            far-field boundary (in `body`)
//                        wall_body*           aircraft surface (in `body`)
//                        wall_<R>*            blades and hub of rotor <R> (in `rotor_<R>`)
//                        interface_<R>_inner  rotor zone side of the sliding interface (in `rotor_<R>`)
//                        interface_<R>_outer  parent zone side of the same surface (in `body`, or in
//                                             `tilt_<R>` when the rotor tilts)
//                        interface_tilt_<R>_inner / _outer  the tilt zone's interface (in `tilt_<R>` / `body`)
// <R> is the rotor's name from the aircraft file (FLU, left, ...). The two interface groups of
// a rotor cover the same surface of revolution (cylinder side and both caps) but are meshed
// independently: no node is shared between zones. Every boundary face of a zone is in exactly
// one 2-D group; the solver's reader takes the boundary kind from the prefix (wall, farfield,
// interface) and the zone of a face from the cells it bounds.
#include <optional>
#include <string>
#include <string_view>

namespace flightsim::meshgen {

inline constexpr std::string_view body_zone_name = "body";
inline constexpr std::string_view farfield_name = "farfield";
inline constexpr std::string_view body_wall_name = "wall_body";

[[nodiscard]] std::string rotor_zone_name(std::string_view rotor);       // rotor_<R>
[[nodiscard]] std::string tilt_zone_name(std::string_view rotor);        // tilt_<R>, also its interfaces' infix
[[nodiscard]] std::string rotor_wall_name(std::string_view rotor);       // wall_<R>
[[nodiscard]] std::string interface_inner_name(std::string_view rotor);  // interface_<R>_inner
[[nodiscard]] std::string interface_outer_name(std::string_view rotor);  // interface_<R>_outer

enum class GroupRole { farfield, body_wall, rotor_wall, interface_inner, interface_outer, unknown };

struct GroupName {
  GroupRole role = GroupRole::unknown;
  std::string rotor;  // for rotor_wall and interface_*
};

// What a 2-D group name means under the contract.
[[nodiscard]] GroupName parse_surface_group(std::string_view name);
// The rotor a 3-D group names ("rotor_<R>" -> R), nullopt for `body` or anything else.
[[nodiscard]] std::optional<std::string> rotor_of_zone(std::string_view name);
// The rotor whose nacelle a 3-D group is ("tilt_<R>" -> R), nullopt otherwise.
[[nodiscard]] std::optional<std::string> tilting_rotor_of_zone(std::string_view name);

}  // namespace flightsim::meshgen
