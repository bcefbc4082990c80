// SPDX-License-Identifier: MIT
#pragma once
// The conformal layout (MeshRequest::conformal_zones, bladeless zones only): ONE Gmsh model,
// the far-field sphere minus the aircraft fragmented with the zone cylinders, so that each
// cylinder is a volume of its own whose faces and nodes the body zone shares. The cylinder
// faces are internal: no 2-D group names them (the solver reads every 3-D element as one
// conformal mesh; an actuator disk does not turn, so its zone need not slide).
#include "meshgen/mesh_request.hpp"

namespace flightsim::meshgen::detail {

// Builds the geometry in the current model with groups body, rotor_<R>, farfield, wall_body
// and the size fields: interface_m on and inside the cylinders, body_m on the aircraft,
// growing to far_m. Throws GeometryError for a resolved zone or zones touching the body or
// each other (volume balance).
void build_conformal_model(const MeshRequest& r);

}  // namespace flightsim::meshgen::detail
