// SPDX-License-Identifier: MIT
#pragma once
// The mesh naming contract (common/mesh_naming/naming.hpp), under meshgen's names.
#include "mesh_naming/naming.hpp"

namespace flightsim::meshgen {

using mesh_naming::body_wall_name;
using mesh_naming::body_zone_name;
using mesh_naming::farfield_name;
using mesh_naming::GroupName;
using mesh_naming::GroupRole;
using mesh_naming::interface_inner_name;
using mesh_naming::interface_outer_name;
using mesh_naming::parse_surface_group;
using mesh_naming::pitch_zone_name;
using mesh_naming::pitched_blade_of_zone;
using mesh_naming::pitched_blade_wall_name;
using mesh_naming::rotor_of_zone;
using mesh_naming::rotor_wall_name;
using mesh_naming::rotor_zone_name;
using mesh_naming::tilt_zone_name;
using mesh_naming::tilting_rotor_of_zone;

}  // namespace flightsim::meshgen
