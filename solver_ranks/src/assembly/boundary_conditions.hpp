// SPDX-License-Identifier: MIT
#pragma once
// Ghost state on a physical boundary face; the face flux is then the ordinary Roe flux.
#include "mesh/mesh.hpp"
#include "numerics/boundary_states.hpp"

#include <span>

namespace flightsim::solver {

struct BoundaryData {
  Primitive freestream;  // inertial frame: the wind is the free stream (DESIGN §4)
  // Sliding interfaces (assembly/sliding_interface.hpp): the ghost state of every boundary face
  // f at interface_ghost[f - n_interior], refreshed by the solver before each use; with
  // interface_fluxes_by_piece the interface faces' fluxes come from the overlap pieces instead.
  std::span<const Primitive> interface_ghost{};
  FaceIdx n_interior = 0;
  bool interface_fluxes_by_piece = false;
};

inline Primitive ghost_state(BoundaryKind kind, FaceIdx f, const Primitive& inside, const FaceFrame& face,
                             const BoundaryData& bc, const GasParams& gas) noexcept {
  switch (kind) {
    case BoundaryKind::wall: return slip_wall_ghost(inside, face);
    case BoundaryKind::farfield: return farfield_ghost(inside, bc.freestream, face, gas);
    case BoundaryKind::interface: return bc.interface_ghost.empty() ? inside : bc.interface_ghost[f - bc.n_interior];
  }
  return inside;
}

}  // namespace flightsim::solver
