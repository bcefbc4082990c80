// SPDX-License-Identifier: MIT
#include "sampling/lattice_sampler.hpp"

#include "numerics/q_criterion.hpp"
#include "sampling/nearest_centre.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <optional>
#include <tuple>

namespace flightsim::solver {

LatticeGeometry plane_lattice(const LatticeGeometry& volume, int normal_axis, double offset, std::array<int, 2> dims) {
  LatticeGeometry g = volume;
  double* origin[3] = {&g.origin.x, &g.origin.y, &g.origin.z};
  double* spacing[3] = {&g.spacing.x, &g.spacing.y, &g.spacing.z};
  *origin[normal_axis] = offset;
  g.dims[normal_axis] = 1;
  int k = 0;
  for (int a = 0; a < 3; ++a) {
    if (a == normal_axis) continue;
    const double extent = *spacing[a] * (volume.dims[a] - 1);
    g.dims[a] = dims[k++];
    *spacing[a] = extent / (g.dims[a] - 1);
  }
  return g;
}

namespace {
constexpr double none = std::numeric_limits<double>::max();
}  // namespace

LatticeSampler::LatticeSampler(const Mesh& mesh, const LatticeGeometry& g, Exchange* exchange)
    : geometry_(g), exchange_(exchange), mesh_(mesh) {
  const std::size_t n = g.size();
  std::vector<CellIdx> owned(mesh.n_owned);
  std::iota(owned.begin(), owned.end(), CellIdx{0});
  const NearestCentre all(mesh, owned);
  std::vector<double> dist(n), owner(n);
  std::vector<CellIdx> nearest(n);
  for (int k = 0; k < g.dims[2]; ++k)
    for (int j = 0; j < g.dims[1]; ++j)
      for (int i = 0; i < g.dims[0]; ++i) {
        const std::size_t p = (static_cast<std::size_t>(k) * g.dims[1] + j) * g.dims[0] + i;
        const Vec3 x{g.origin.x + i * g.spacing.x, g.origin.y + j * g.spacing.y, g.origin.z + k * g.spacing.z};
        std::tie(dist[p], nearest[p]) = all.nearest(x);
      }
  std::vector<double> global(dist);
  const int rank = exchange_ ? exchange_->rank() : 0;
  if (exchange_) exchange_->min(global);
  for (std::size_t p = 0; p < n; ++p) owner[p] = dist[p] < none && dist[p] == global[p] ? rank : none;
  if (exchange_) exchange_->min(owner);  // ties to the lower rank
  // Each point's zone, from its owner (zone + 1 summed, 0 elsewhere).
  std::vector<double> zone(n, 0.0);
  for (std::size_t p = 0; p < n; ++p)
    if (owner[p] == rank) zone[p] = 1.0 + mesh.cells.zone[nearest[p]];
  if (exchange_) exchange_->sum(zone);
  for (std::size_t p = 0; p < n; ++p) {
    if (zone[p] > 1.5) {
      turning_point_.push_back(static_cast<std::uint32_t>(p));
      turning_zone_.push_back(static_cast<ZoneIdx>(zone[p] - 1.0));
    } else if (owner[p] == rank) {
      point_.push_back(static_cast<std::uint32_t>(p)), cell_.push_back(nearest[p]);
    }
  }
  turning_zones_.assign(turning_zone_.begin(), turning_zone_.end());
  std::sort(turning_zones_.begin(), turning_zones_.end());
  turning_zones_.erase(std::unique(turning_zones_.begin(), turning_zones_.end()), turning_zones_.end());
  for (const ZoneIdx z : turning_zones_) {
    std::vector<CellIdx> in_zone;
    for (CellIdx i = 0; i < mesh.n_owned; ++i)
      if (mesh.cells.zone[i] == z) in_zone.push_back(i);
    zone_centres_.emplace(z, std::make_shared<const NearestCentre>(mesh, in_zone));
  }
  values_.assign(quantities.size() * n, 0.0);
  const int ranks = exchange_ ? exchange_->size() : 1;
  slab_ = {g.dims[2] * rank / ranks, g.dims[2] * (rank + 1) / ranks};
}

void LatticeSampler::write_values(std::size_t p, CellIdx c, const Field5& q, const GasParams& gas, const Rotation& rot,
                                  const GradientField& grad) {
  const std::size_t n = geometry_.size();
  const Primitive w = to_primitive(gather_conserved(q, c), gas);
  const Vec3 u{w.u, w.v, w.w};
  const Vec3 body{dot(Vec3{rot.r0.x, rot.r1.x, rot.r2.x}, u), dot(Vec3{rot.r0.y, rot.r1.y, rot.r2.y}, u),
                  dot(Vec3{rot.r0.z, rot.r1.z, rot.r2.z}, u)};
  const PrimitiveGradient& g = grad.g[c];
  values_[0 * n + p] = norm(u);
  values_[1 * n + p] = body.x;
  values_[2 * n + p] = body.y;
  values_[3 * n + p] = body.z;
  values_[4 * n + p] = w.p;
  values_[5 * n + p] = q_criterion(g.u, g.v, g.w);
}

void LatticeSampler::sample(const Field5& q, const GasParams& gas, const RigidPose& pose, const GradientField& grad,
                            std::span<const RigidPose> zone_poses) {
  std::fill(values_.begin(), values_.end(), 0.0);
  const Rotation rot = rotation_of(pose.attitude);
  for (std::size_t m = 0; m < point_.size(); ++m) write_values(point_[m], cell_[m], q, gas, rot, grad);
  // Points in turning zones: the zone's cell nearest to where the point is in the zone's own
  // frame, x_zone = R_z^T (T_b + R_b x - T_z), over all ranks (ties to the lower rank).
  const std::size_t nt = turning_point_.size();
  // While every such zone sits at the body's pose (an actuator disk's zone never turns) each
  // point is where it was, so the last search's cells hold: it is not repeated. The poses are
  // the same on every rank, so the ranks agree on whether to search (it is collective).
  bool at_body = true;
  for (const ZoneIdx z : turning_zones_) at_body = at_body && (z >= zone_poses.size() || same_pose(zone_poses[z], pose));
  const bool search = nt > 0 && !(at_body && searched_at_body_);
  searched_at_body_ = at_body;
  const int rank = exchange_ ? exchange_->rank() : 0;
  if (search) {
    distance_.assign(nt, none), owner_.assign(nt, none), nearest_.assign(nt, 0);
    const LatticeGeometry& g = geometry_;
    for (std::size_t m = 0; m < nt; ++m) {
      const std::size_t p = turning_point_[m];
      const int i = static_cast<int>(p % g.dims[0]), j = static_cast<int>(p / g.dims[0] % g.dims[1]),
                k = static_cast<int>(p / (static_cast<std::size_t>(g.dims[0]) * g.dims[1]));
      Vec3 x{g.origin.x + i * g.spacing.x, g.origin.y + j * g.spacing.y, g.origin.z + k * g.spacing.z};
      if (turning_zone_[m] < zone_poses.size() && !same_pose(zone_poses[turning_zone_[m]], pose)) {  // else it is where it was
        const RigidPose& z = zone_poses[turning_zone_[m]];
        const Vec3 world = pose.translation + apply(rot, x) - z.translation;
        const Rotation rz = rotation_of(z.attitude);
        x = {dot(Vec3{rz.r0.x, rz.r1.x, rz.r2.x}, world), dot(Vec3{rz.r0.y, rz.r1.y, rz.r2.y}, world),
             dot(Vec3{rz.r0.z, rz.r1.z, rz.r2.z}, world)};
      }
      std::tie(distance_[m], nearest_[m]) = zone_centres_.at(turning_zone_[m])->nearest(x);
    }
    std::vector<double> best(distance_);
    if (exchange_) exchange_->min(best);
    for (std::size_t m = 0; m < nt; ++m) owner_[m] = distance_[m] < none && distance_[m] == best[m] ? rank : none;
    if (exchange_) exchange_->min(owner_);
  }
  for (std::size_t m = 0; m < nt; ++m)
    if (owner_[m] == rank) write_values(turning_point_[m], nearest_[m], q, gas, rot, grad);
  if (exchange_) exchange_->sum(values_);
}

}  // namespace flightsim::solver
