// SPDX-License-Identifier: MIT
#pragma once
// Sliding interfaces between a turning zone and its parent (DESIGN §4): the patches
// `interface_<R>_inner` (the turning zone's side) and `interface_<R>_outer` (the parent's copy of
// the same surface of revolution, meshed independently). As the zones turn, the overlap of
// every face pair (i, j) is recomputed (interface/interface_overlap.hpp) and
//   - ghost states follow the references' eq. (4): q_b,i = sum_j w_ij q_j, w_ij = S_ij / S_i,
//     on both sides (each face keeps its own Roe flux: a uniform flow stays uniform exactly), or
//   - with `conservative`, the flux is computed once per overlap piece, on the inner face's
//     geometry with area S_ij, and given to both cells with opposite signs: mass, momentum and
//     energy then cross the interface exactly (the outer cells' closure is off by the facets'
//     mismatch, so a uniform flow is kept only to that).
// q_j is the other side's cell state for the gradients, then its reconstructed face state for
// the fluxes. The turn angle comes from the zones' poses, about the interface axis.
// Serial (every face of both sides on this process) for now.
#include "assembly/boundary_conditions.hpp"
#include "assembly/fields.hpp"
#include "assembly/residual.hpp"
#include "interface/interface_overlap.hpp"
#include "motion/grid_geometry.hpp"

#include <span>
#include <string>
#include <vector>

namespace flightsim::solver {

// A rotor's interface: its name R (the patches' infix), hub and axis in the mesh's frame.
struct InterfaceAxis {
  std::string name;
  Vec3 hub, axis;
};

// Patch pairs `interface_<R>_inner` / `_outer` in the mesh, each with the zone on either side.
struct InterfacePatches {
  std::string name;
  std::size_t inner_patch, outer_patch;
  ZoneIdx inner_zone, outer_zone;
};
// Throws MeshError for an unpaired interface patch or a patch whose faces span several zones.
[[nodiscard]] std::vector<InterfacePatches> find_interface_patches(const Mesh& mesh);

// Turn of `inner` relative to `outer` about `axis` (outer's frame), radians in (-pi, pi].
[[nodiscard]] double relative_turn(const RigidPose& outer, const RigidPose& inner, const Vec3& axis) noexcept;

class SlidingInterfaces {
 public:
  // One axis per interface of the mesh (by name); throws MeshError if one is missing or a side
  // is not a surface of revolution about it.
  SlidingInterfaces(const Mesh& mesh, std::span<const InterfaceAxis> axes, bool conservative);

  [[nodiscard]] bool empty() const noexcept { return pairs_.empty(); }
  [[nodiscard]] bool conservative() const noexcept { return conservative_; }
  [[nodiscard]] std::size_t pieces() const noexcept;

  // Overlaps at the zones' current poses (one pose per zone).
  void update(std::span<const RigidPose> zone_poses);

  // Ghost state of every interface face (index f - n_interior of `ghost`); with `grad`, from
  // the other side's reconstructed face states, else from its cell states.
  void fill_ghosts(const GridGeometry& geo, const PrimitiveField& prim, const GradientField* grad,
                   std::vector<Primitive>& ghost) const;

  // Conservative option: the flux of every overlap piece into both cells.
  ResidualStats add_piece_fluxes(const GridGeometry& geo, const PrimitiveField& prim, const GradientField& grad,
                                 const SchemeParams& prm, Field5& res, std::vector<double>& spectral) const;

 private:
  struct Pair {
    InterfacePatches patches;
    Vec3 axis;
    InterfaceSide inner, outer;
    InterfaceOverlap overlap;
    std::vector<double> w_inner, w_outer;  // per piece: S_ij / S_i and S_ij / S_j
    std::vector<std::uint32_t> by_outer;   // pieces ordered by outer face
    std::vector<std::uint32_t> outer_offset;
  };
  const Mesh& mesh_;
  bool conservative_;
  std::vector<Pair> pairs_;
};

}  // namespace flightsim::solver
