// SPDX-License-Identifier: MIT
#pragma once
// Overlap areas S_ij of a sliding interface: face i of the inner side (the rotor zone's
// boundary, turned by phi about the axis) against face j of the outer side (the body zone's
// copy), measured in the surface's parameter plane (interface_side.hpp). The solver forms
// ghost states q_i = sum_j w_ij q_j with w_ij = S_ij / sum_j' S_ij' and one flux per piece.
//
// On the cylinder side both sides tile the same rectangle, so sum_j S_ij = S_i to round-off.
// On the caps each side is a polygon inscribed in the rim circle with its own rim vertices:
// next to the rim a face is covered up to a sliver of relative size O(h / R) (the gap between
// two chords of length h is O(h^2 / R) deep). The normalised weights absorb it;
// inner_uncovered / outer_uncovered report it.
#include "interface/interface_side.hpp"

#include <cstdint>
#include <vector>

namespace flightsim::solver {

struct OverlapPiece {
  std::uint32_t inner = 0, outer = 0;  // face indices
  double area = 0.0;                   // in the parameter plane
};

struct InterfaceOverlap {
  std::vector<OverlapPiece> pieces;  // sorted by (inner, outer), one per overlapping pair
  std::vector<double> inner_param_area, outer_param_area;
  std::vector<double> inner_uncovered, outer_uncovered;  // 1 - sum of the face's pieces / its area
  std::vector<SurfacePart> inner_part, outer_part;
};

enum class OverlapSearch : std::uint8_t {
  binned,     // the outer side's bins: what the solver uses
  all_pairs,  // every outer face on the same part: the reference for tests
};

// Pieces below 1e-14 of the smaller face's area are round-off from shared edges and corners.
inline constexpr double negligible_overlap = 1e-14;

// Work arrays of the functions below, kept by a caller that recomputes an overlap every step:
// once grown, nothing is allocated again. Each function uses them as its own scratch (none
// keeps anything in them between calls), so one set serves all of them in turn.
struct OverlapScratch {
  std::vector<std::uint32_t> marks, candidates;
  std::vector<double> sums;
};

// Overlap of `inner` turned by phi (radians, right-handed about the axis) with `outer`.
// Throws InterfaceError when the two sides are not on the same surface.
[[nodiscard]] InterfaceOverlap compute_overlap(const InterfaceSide& inner, const InterfaceSide& outer, double phi,
                                               OverlapSearch search = OverlapSearch::binned);
// The same into `out`, reusing its vectors.
void compute_overlap(const InterfaceSide& inner, const InterfaceSide& outer, double phi, InterfaceOverlap& out,
                     OverlapScratch& scratch, OverlapSearch search = OverlapSearch::binned);

// Per piece: its share of its inner face's covered area (sums to 1 over each covered face).
[[nodiscard]] std::vector<double> weights_inner(const InterfaceOverlap& overlap);
void weights_inner(const InterfaceOverlap& overlap, std::vector<double>& w);
// Per piece: its share of its outer face's covered area.
[[nodiscard]] std::vector<double> weights_outer(const InterfaceOverlap& overlap);
void weights_outer(const InterfaceOverlap& overlap, std::vector<double>& w, OverlapScratch& scratch);

// Connected components of the overlap graph: its nodes are the inner faces (0 .. n_in - 1) and
// then the outer ones (n_in + j), each piece joins its two faces. Component numbers from 0, in
// order of each component's first node; a face without pieces is a component of its own.
[[nodiscard]] std::vector<std::uint32_t> overlap_components(const InterfaceOverlap& overlap);
void overlap_components(const InterfaceOverlap& overlap, std::vector<std::uint32_t>& id, OverlapScratch& scratch);

}  // namespace flightsim::solver
