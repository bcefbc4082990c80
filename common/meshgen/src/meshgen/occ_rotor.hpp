// SPDX-License-Identifier: MIT
#pragma once
// Rotor zones as OpenCASCADE solids in the current Gmsh model (gmsh must be initialised).
#include "meshgen/mesh_request.hpp"

#include <vector>

namespace flightsim::meshgen {

// A blade: a loft through NACA sections at radii from blade_start_m to the tip, each placed by
// blade_point (twist, collective, taper); flat root and tip faces. Returns the volume tag.
[[nodiscard]] int add_blade(const RotorZoneSpec& zone, int k);

// The zone's cylinder (radius zone_radius_m, ±zone_half_height_m about the hub): the body
// zone's tool, and the shape of the rotor zone before the blades are cut out.
[[nodiscard]] int add_zone_cylinder(const RotorZoneSpec& zone);
// The tilt zone's cylinder about its tilt line (OCC volume tag).
[[nodiscard]] int add_tilt_cylinder(const TiltZoneSpec& tilt);

// Blade k's pitch zone cylinder about its pitch axis (zone.pitch must be set).
[[nodiscard]] int add_pitch_cylinder(const RotorZoneSpec& zone, int k);
// Blade k's pitch zone: its cylinder minus the blade. The model is synchronised.
[[nodiscard]] int add_pitch_zone(const RotorZoneSpec& zone, int k);

// The rotor zone's volume: cylinder minus blades and hub (resolved; with pitch zones minus
// their cylinders instead), or an extruded disk whose
// mesh is `layers` prism layers (actuator disk). Returns the volume tag; the model is synchronised.
[[nodiscard]] int add_rotor_zone(const RotorZoneSpec& zone, int layers);

}  // namespace flightsim::meshgen
