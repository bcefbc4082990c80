// SPDX-License-Identifier: MIT
#pragma once
// Aircraft bodies as OpenCASCADE solids in the current Gmsh model, shaped from the aircraft's
// overall size and placed around its rotor zones so that none touches a zone.
//
// Multicopter (SD-03-like): a cabin with rounded edges below the rotor zones (60 % of the
// length, 30 % of the width), a pylon on its top and one arm per rotor axis, running in the
// gap between a coaxial pair (or just below a single rotor's zone) to the axis.
// Tiltrotor (V-22-like): an ellipsoidal fuselage (length L, 17 % L high, 15 % L wide), a
// NACA 0021 wing from nacelle to nacelle on its top, a nacelle under each proprotor zone, a
// horizontal tail and two fins.
#include "meshgen/airframe_parts.hpp"
#include "meshgen/mesh_request.hpp"

namespace flightsim::meshgen {

// One fused solid (the model is synchronised) and its parts: multicopter cabin, pylon, arms;
// tiltrotor fuselage, wing, nacelle_<rotor>, tail.
struct Airframe {
  int volume = -1;
  AirframeParts parts;
};
[[nodiscard]] Airframe add_multicopter_body(const MeshRequest& r);
[[nodiscard]] Airframe add_tiltrotor_body(const MeshRequest& r);

}  // namespace flightsim::meshgen
