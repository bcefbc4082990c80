// SPDX-License-Identifier: MIT
#include "motion/grid_geometry.hpp"

#include "mesh/polygon_geometry.hpp"

#include <algorithm>
#include <utility>

namespace flightsim::solver {

namespace {

void update_faces(const Mesh& mesh, GridGeometry& g) {
  const FaceSoA& F = mesh.faces;
  for (FaceIdx f = 0; f < mesh.n_faces(); ++f) {
    const std::uint32_t b = F.node_offset[f];
    const int n = static_cast<int>(F.node_offset[f + 1] - b);
    const auto pg = polygon_geometry(n, [&](int k) {
      const NodeIdx v = F.nodes[b + k];
      return Vec3{g.nodes.x[v], g.nodes.y[v], g.nodes.z[v]};
    });
    const double a = norm(pg.area_vector);
    g.area[f] = a;
    g.nx[f] = pg.area_vector.x / a, g.ny[f] = pg.area_vector.y / a, g.nz[f] = pg.area_vector.z / a;
    g.fx[f] = pg.centroid.x, g.fy[f] = pg.centroid.y, g.fz[f] = pg.centroid.z;
  }
}

void update_face_offsets(const Mesh& mesh, GridGeometry& g) {
  const FaceSoA& F = mesh.faces;
  g.owner_offset.resize(mesh.n_faces());
  g.neighbour_offset.resize(F.n_interior);
  for (FaceIdx f = 0; f < mesh.n_faces(); ++f) {
    const Vec3 xf{g.fx[f], g.fy[f], g.fz[f]};
    const CellIdx i = F.owner[f];
    g.owner_offset[f] = xf - Vec3{g.cx[i], g.cy[i], g.cz[i]};
    if (f < F.n_interior) {
      const CellIdx j = F.neighbour[f];
      g.neighbour_offset[f] = xf - Vec3{g.cx[j], g.cy[j], g.cz[j]};
    }
  }
}

}  // namespace

GridGeometry make_static_geometry(const Mesh& mesh) {
  GridGeometry g;
  const FaceSoA& F = mesh.faces;
  g.nx = F.nx, g.ny = F.ny, g.nz = F.nz, g.area = F.area, g.fx = F.cx, g.fy = F.cy, g.fz = F.cz;
  g.vn_grid.assign(mesh.n_faces(), 0.0);
  g.volume = mesh.cells.volume, g.cx = mesh.cells.cx, g.cy = mesh.cells.cy, g.cz = mesh.cells.cz;
  g.nodes = mesh.nodes;
  g.nodes_prev = mesh.nodes;
  g.swept.assign(mesh.n_faces(), 0.0);
  g.swept_prev.assign(mesh.n_faces(), 0.0);
  update_face_offsets(mesh, g);
  return g;
}

void place_at_pose(const Mesh& mesh, const RigidPose& pose, GridGeometry& g) {
  place_zones_at_poses(mesh, std::span<const RigidPose>(&pose, 1), g);
}

void place_zones_at_poses(const Mesh& mesh, std::span<const RigidPose> zone_poses, GridGeometry& g) {
  // One pose for every zone (one given, or all the same, as actuator disks' zones): the rotation
  // matrix once (the common case, and bit-identical to taking it per node).
  const bool single = std::all_of(zone_poses.begin(), zone_poses.end(),
                                  [&](const RigidPose& p) { return same_pose(p, zone_poses[0]); });
  const Rotation r0 = rotation_of(zone_poses[0].attitude);
  auto place = [&](ZoneIdx z, const Vec3& x) {
    if (single || z == shared_zone_node) return zone_poses[0].translation + apply(r0, x);
    return zone_poses[z].translation + apply(rotation_of(zone_poses[z].attitude), x);
  };
  for (NodeIdx v = 0; v < mesh.n_nodes(); ++v) {
    const Vec3 x = place(single ? 0 : mesh.node_zone[v], {mesh.nodes.x[v], mesh.nodes.y[v], mesh.nodes.z[v]});
    g.nodes.x[v] = x.x, g.nodes.y[v] = x.y, g.nodes.z[v] = x.z;
  }
  for (CellIdx c = 0; c < mesh.n_cells(); ++c) {
    const Vec3 x = place(single ? 0 : mesh.cells.zone[c], {mesh.cells.cx[c], mesh.cells.cy[c], mesh.cells.cz[c]});
    g.cx[c] = x.x, g.cy[c] = x.y, g.cz[c] = x.z;
  }
  update_faces(mesh, g);
  update_face_offsets(mesh, g);
}

void move_to_pose(const Mesh& mesh, const RigidPose& next, double dt, const BdfCoefficients& bdf, GridGeometry& g) {
  move_zones_to_poses(mesh, std::span<const RigidPose>(&next, 1), dt, bdf, g);
}

void move_zones_to_poses(const Mesh& mesh, std::span<const RigidPose> next, double dt, const BdfCoefficients& bdf,
                  GridGeometry& g) {
  std::swap(g.nodes, g.nodes_prev);  // buffers only; place_at_pose overwrites g.nodes
  std::swap(g.swept, g.swept_prev);
  place_zones_at_poses(mesh, next, g);
  const FaceSoA& F = mesh.faces;
  for (FaceIdx f = 0; f < mesh.n_faces(); ++f) {
    const std::uint32_t b = F.node_offset[f];
    const int n = static_cast<int>(F.node_offset[f + 1] - b);
    auto at = [&](const NodeSoA& s) {
      return [&s, &F, b](int k) {
        const NodeIdx v = F.nodes[b + k];
        return Vec3{s.x[v], s.y[v], s.z[v]};
      };
    };
    g.swept[f] = polygon_swept_volume(n, at(g.nodes_prev), at(g.nodes));
    g.vn_grid[f] = (bdf.a0 * g.swept[f] - bdf.a2 * g.swept_prev[f]) / (dt * g.area[f]);
  }
}

}  // namespace flightsim::solver
