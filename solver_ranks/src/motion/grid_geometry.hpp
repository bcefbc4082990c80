// SPDX-License-Identifier: MIT
#pragma once
// Current geometry of a (rigidly) moving mesh and the GCL face speeds of the space-time
// control volume. For BDF2 in physical time the discrete GCL reads
//   (3 V^{n+1} - 4 V^n + V^{n-1}) / (2 dt) = sum_f (vn A)_f,
// which holds per cell to round-off with (vn A)_f = (3 dV_f^{n+1/2} - dV_f^{n-1/2}) / (2 dt),
// dV_f the volume the face sweeps between two poses (polygon_geometry.hpp); BDF1 uses
// (vn A)_f = dV_f^{n+1/2} / dt. A uniform flow then stays uniform to round-off.
#include "mesh/mesh.hpp"
#include "motion/rigid_pose.hpp"
#include "numerics/euler_flux.hpp"

#include <span>
#include <vector>

namespace flightsim::solver {

struct GridGeometry {
  // faces
  std::vector<double> nx, ny, nz, area, fx, fy, fz, vn_grid;
  // cells
  std::vector<double> volume, cx, cy, cz;
  // per face, face centroid minus owner centre (all faces) and minus neighbour centre (interior
  // faces): the MUSCL offsets, kept so that the flux loop reads them in face order
  std::vector<Vec3> owner_offset, neighbour_offset;
  // node positions at the current and previous pose (inertial frame)
  NodeSoA nodes, nodes_prev;
  // swept volumes of the last two pose changes
  std::vector<double> swept, swept_prev;
};

// Face f as a flux sees it: unit normal out of the owner, area, the grid's normal speed.
[[nodiscard]] inline FaceFrame face_frame(const GridGeometry& g, FaceIdx f) {
  return {{g.nx[f], g.ny[f], g.nz[f]}, g.area[f], g.vn_grid[f]};
}

// Geometry of the mesh at rest in its own frame (vn_grid = 0).
[[nodiscard]] GridGeometry make_static_geometry(const Mesh& mesh);

// Moves every node to the pose, recomputes face normals, areas and centroids and cell
// centroids (cell volumes are invariant under rigid motion). No allocation.
void place_at_pose(const Mesh& mesh, const RigidPose& pose, GridGeometry& g);
// The same with a pose per zone (Mesh::zones; or one pose for all). Nodes shared by several
// zones (conformal zones) take the first pose: such zones must move together (FlowSolver checks).
void place_zones_at_poses(const Mesh& mesh, std::span<const RigidPose> zone_poses, GridGeometry& g);

// BDF coefficients of the physical time derivative: (a0 q^{n+1} - a1 q^n + a2 q^{n-1}) / dt.
struct BdfCoefficients {
  double a0, a1, a2;
};
constexpr BdfCoefficients bdf1{1.0, 1.0, 0.0};
constexpr BdfCoefficients bdf2{1.5, 2.0, 0.5};

// Moves from the current pose to `next`, and sets vn_grid from the swept volumes with the GCL
// weights of `bdf`. No allocation.
void move_to_pose(const Mesh& mesh, const RigidPose& next, double dt, const BdfCoefficients& bdf, GridGeometry& g);
void move_zones_to_poses(const Mesh& mesh, std::span<const RigidPose> next_zone_poses, double dt, const BdfCoefficients& bdf,
                  GridGeometry& g);

}  // namespace flightsim::solver
