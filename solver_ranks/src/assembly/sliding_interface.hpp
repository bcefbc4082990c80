// SPDX-License-Identifier: MIT
#pragma once
// Sliding interfaces between a turning zone and its parent (DESIGN §4): the patches
// `interface_<R>_inner` (the turning zone's side) and `interface_<R>_outer` (the parent's copy of
// the same surface of revolution, meshed independently). As the zones turn, the overlap of
// every face pair (i, j) is recomputed (interface/interface_overlap.hpp) and
//   - ghost states follow the references' eq. (4): q_b,i = sum_j w_ij q_j, w_ij = S_ij / S_i,
//     on both sides (each face keeps its own Roe flux: a uniform flow stays uniform exactly), or
//   - with `conservative`, the flux is computed once per overlap piece and given to both cells
//     with opposite signs: mass, momentum and energy cross the interface exactly. A piece's
//     space-time area vector starts as its share of the inner face's, (S_i n_i, S_i vn_i) w_ij;
//     the two sides' facets are different chords of the surface, so the outer faces' sums miss
//     their own vectors by O(h / R) (a uniform flow drifted 7e-2 in a revolution). The smallest
//     area-weighted correction c_ij = a_ij (l_i + m_j) that restores every face's sum on both
//     sides (a graph-Laplacian system on the overlap graph, solved by conjugate gradients)
//     closes every cell but for each part's rim mismatch (side and caps are separate graphs,
//     and the two sides' rim polygons differ): a uniform flow then drifts 2e-5 a revolution.
// q_j is the other side's cell state for the gradients, then its reconstructed face state for
// the fluxes. The turn angle comes from the zones' poses, about the interface axis.
// On a partition each rank holds the faces of its own cells: the sides' faces are gathered
// once into one order sorted by (owner cell's global id, centroid), so every rank computes
// the same overlap whatever the rank count; each refresh gathers every face's state (one
// reduction for all interfaces), and a piece whose two faces live on two ranks is computed
// on both, from the same numbers, each adding its own cell's share.
#include "assembly/boundary_conditions.hpp"
#include "mesh/fields.hpp"
#include "assembly/residual.hpp"
#include "interface/interface_overlap.hpp"
#include "motion/grid_geometry.hpp"
#include "parallel/exchange.hpp"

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
  std::size_t inner_patch = 0, outer_patch = 0;
  ZoneIdx inner_zone = 0, outer_zone = 0;
};
// Throws MeshError for an unpaired interface patch or a patch whose faces span several zones.
// With an exchange: collective (a rank may hold none of a patch's faces).
[[nodiscard]] std::vector<InterfacePatches> find_interface_patches(const Mesh& mesh, Exchange* exchange = nullptr);

// Turn of `inner` relative to `outer` about `axis` (outer's frame), radians in (-pi, pi].
[[nodiscard]] double relative_turn(const RigidPose& outer, const RigidPose& inner, const Vec3& axis) noexcept;

// Wall time spent in each part since construction (`flightsim bench interface`).
struct InterfaceTiming {
  double update_s = 0.0, ghosts_s = 0.0, fluxes_s = 0.0;
  std::uint64_t closure_iterations = 0;  // conservative: conjugate-gradient iterations of the closures
  [[nodiscard]] double total_s() const noexcept { return update_s + ghosts_s + fluxes_s; }
};

class SlidingInterfaces {
 public:
  // One axis per interface of the mesh (by name); throws MeshError if one is missing or a side
  // is not a surface of revolution about it.
  // Collective with an exchange.
  SlidingInterfaces(const Mesh& mesh, std::span<const InterfaceAxis> axes, bool conservative,
                    Exchange* exchange = nullptr);

  [[nodiscard]] bool empty() const noexcept { return pairs_.empty(); }
  [[nodiscard]] bool conservative() const noexcept { return conservative_; }
  [[nodiscard]] std::size_t pieces() const noexcept;
  [[nodiscard]] std::size_t faces() const noexcept;  // of both sides of every interface
  [[nodiscard]] const InterfaceTiming& timing() const noexcept { return timing_; }

  // Overlaps at the zones' current poses (one pose per zone, or one for all), and the inner
  // faces' current geometry for the pieces. Collective.
  void update(std::span<const RigidPose> zone_poses, const GridGeometry& geo);

  // Ghost state of every interface face of this rank (index f - n_interior of `ghost`); with
  // `grad`, from the other side's reconstructed face states, else from its cell states.
  // Collective; keeps the gathered states for add_piece_fluxes.
  void fill_ghosts(const GridGeometry& geo, const PrimitiveField& prim, const GradientField* grad,
                   std::vector<Primitive>& ghost);

  // Conservative option: the flux of every overlap piece into the cells of this rank, from the
  // states of the last fill_ghosts.
  void add_piece_fluxes(const SchemeParams& prm, Field5& res, std::vector<double>& spectral) const;

 private:
  static constexpr std::uint32_t not_here = 0xffffffffu;
  // One side's faces in the global (sorted) order: which are this rank's.
  struct SideFaces {
    std::vector<FaceIdx> local;             // by global index: the mesh face here, or not_here
    std::vector<std::uint32_t> global;      // by this rank's face (patch order): its global index
  };
  // A pair's work arrays, kept so that a step allocates nothing once they have grown.
  struct Work {
    OverlapScratch overlap;
    std::vector<std::uint32_t> fill, component;
    std::vector<double> alpha, degree, mismatch, count, b, r, d, q, z;  // the closure's CG
  };
  struct Pair {
    InterfacePatches patches;
    Vec3 axis;
    SideFaces in, out;
    InterfaceSide inner, outer;
    InterfaceOverlap overlap;
    std::vector<double> w_inner, w_outer;  // per piece: S_ij / S_i and S_ij / S_j
    std::vector<std::uint32_t> by_outer;   // pieces ordered by outer face
    std::vector<std::uint32_t> outer_offset;
    std::size_t state_offset = 0;          // of its faces' states in states_: inner, then outer
    std::size_t geometry_offset = 0;       // of its faces' (n, area, vn) in face_geometry_: inner, then outer
    std::vector<double> piece_vectors;     // conservative: 4 per piece, (n A, vn A) closed on both sides
    std::vector<double> multipliers;       // the last solve's l_i, m_j per component (the next one's guess)
    Work work;
  };
  [[nodiscard]] std::size_t state_index(const Pair& p, bool inner, std::uint32_t g) const noexcept {
    return p.state_offset + 5 * (inner ? g : p.in.local.size() + g);
  }
  [[nodiscard]] const double* state_of(const Pair& p, bool inner, std::uint32_t g) const noexcept {
    return &states_[state_index(p, inner, g)];
  }
  const Mesh& mesh_;
  bool conservative_;
  Exchange* exchange_;
  std::vector<Pair> pairs_;
  std::vector<double> states_;          // 5 primitives per face of every side, gathered
  std::vector<double> face_geometry_;  // nx ny nz area vn per face of every side, gathered
  void close_pieces(Pair& p);
  mutable InterfaceTiming timing_;
};

}  // namespace flightsim::solver
