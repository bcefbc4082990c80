// SPDX-License-Identifier: MIT
#include "sampling/lattice_sampler.hpp"

#include "numerics/q_criterion.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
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

// Owned cell centres in buckets of about two lattice spacings over the lattice box (with a
// margin): the nearest centre of a point is searched in growing shells of buckets.
class CentreBuckets {
 public:
  CentreBuckets(const Mesh& mesh, const LatticeGeometry& g) {
    for (int a = 0; a < 3; ++a) {
      const double sp = a == 0 ? g.spacing.x : a == 1 ? g.spacing.y : g.spacing.z;
      const double o = a == 0 ? g.origin.x : a == 1 ? g.origin.y : g.origin.z;
      size_[a] = 2.0 * sp;
      lo_[a] = o - 4.0 * sp;
      n_[a] = std::max(1, static_cast<int>(std::ceil(((g.dims[a] - 1) * sp + 8.0 * sp) / size_[a])));
    }
    start_.assign(static_cast<std::size_t>(n_[0]) * n_[1] * n_[2] + 1, 0);
    std::vector<std::size_t> bucket(mesh.n_owned, none_bucket);
    for (CellIdx i = 0; i < mesh.n_owned; ++i) {
      const auto b = bucket_of({mesh.cells.cx[i], mesh.cells.cy[i], mesh.cells.cz[i]});
      if (b) bucket[i] = *b, ++start_[*b + 1];
    }
    for (std::size_t b = 1; b < start_.size(); ++b) start_[b] += start_[b - 1];
    cells_.resize(start_.back());
    std::vector<std::size_t> fill(start_.begin(), start_.end() - 1);
    for (CellIdx i = 0; i < mesh.n_owned; ++i)
      if (bucket[i] != none_bucket) cells_[fill[bucket[i]]++] = i;
  }

  // Nearest owned centre within 8 shells (of zone `zone` only, if given); (none, 0) if there is none.
  std::pair<double, CellIdx> nearest(const Mesh& mesh, const Vec3& x, std::optional<ZoneIdx> zone = {}) const {
    int c[3];
    const double xa[3] = {x.x, x.y, x.z};
    for (int a = 0; a < 3; ++a) c[a] = std::clamp(static_cast<int>(std::floor((xa[a] - lo_[a]) / size_[a])), 0, n_[a] - 1);
    double best = none;
    CellIdx cell = 0;
    const double h = std::min({size_[0], size_[1], size_[2]});
    for (int shell = 0; shell <= 8; ++shell) {
      if (best < none && (shell - 1) * h > std::sqrt(best)) break;
      for (int k = c[2] - shell; k <= c[2] + shell; ++k)
        for (int j = c[1] - shell; j <= c[1] + shell; ++j)
          for (int i = c[0] - shell; i <= c[0] + shell; ++i) {
            if (std::max({std::abs(i - c[0]), std::abs(j - c[1]), std::abs(k - c[2])}) != shell) continue;
            if (i < 0 || j < 0 || k < 0 || i >= n_[0] || j >= n_[1] || k >= n_[2]) continue;
            const std::size_t b = (static_cast<std::size_t>(k) * n_[1] + j) * n_[0] + i;
            for (std::size_t m = start_[b]; m < start_[b + 1]; ++m) {
              const CellIdx e = cells_[m];
              if (zone && mesh.cells.zone[e] != *zone) continue;
              const double dx = mesh.cells.cx[e] - x.x, dy = mesh.cells.cy[e] - x.y, dz = mesh.cells.cz[e] - x.z;
              const double d = dx * dx + dy * dy + dz * dz;
              if (d < best || (d == best && e < cell)) best = d, cell = e;
            }
          }
    }
    return {best, cell};
  }

 private:
  static constexpr std::size_t none_bucket = std::numeric_limits<std::size_t>::max();
  std::optional<std::size_t> bucket_of(const Vec3& x) const {
    const double xa[3] = {x.x, x.y, x.z};
    int c[3];
    for (int a = 0; a < 3; ++a) {
      const double f = std::floor((xa[a] - lo_[a]) / size_[a]);
      if (f < 0.0 || f >= n_[a]) return std::nullopt;
      c[a] = static_cast<int>(f);
    }
    return (static_cast<std::size_t>(c[2]) * n_[1] + c[1]) * n_[0] + c[0];
  }
  double lo_[3]{}, size_[3]{};
  int n_[3]{};
  std::vector<std::size_t> start_;
  std::vector<CellIdx> cells_;
};

LatticeSampler::LatticeSampler(const Mesh& mesh, const LatticeGeometry& g, Exchange* exchange)
    : geometry_(g), exchange_(exchange), mesh_(mesh), buckets_(std::make_shared<const CentreBuckets>(mesh, g)) {
  const std::size_t n = g.size();
  const CentreBuckets& buckets = *buckets_;
  std::vector<double> dist(n), owner(n);
  std::vector<CellIdx> nearest(n);
  for (int k = 0; k < g.dims[2]; ++k)
    for (int j = 0; j < g.dims[1]; ++j)
      for (int i = 0; i < g.dims[0]; ++i) {
        const std::size_t p = (static_cast<std::size_t>(k) * g.dims[1] + j) * g.dims[0] + i;
        const Vec3 x{g.origin.x + i * g.spacing.x, g.origin.y + j * g.spacing.y, g.origin.z + k * g.spacing.z};
        std::tie(dist[p], nearest[p]) = buckets.nearest(mesh, x);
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
  if (nt > 0) {
    const int rank = exchange_ ? exchange_->rank() : 0;
    distance_.assign(nt, none), owner_.assign(nt, none), nearest_.assign(nt, 0);
    const LatticeGeometry& g = geometry_;
    const auto same = [&](const RigidPose& z) {
      return z.translation.x == pose.translation.x && z.translation.y == pose.translation.y &&
             z.translation.z == pose.translation.z && z.attitude.w == pose.attitude.w && z.attitude.x == pose.attitude.x &&
             z.attitude.y == pose.attitude.y && z.attitude.z == pose.attitude.z;
    };
    for (std::size_t m = 0; m < nt; ++m) {
      const std::size_t p = turning_point_[m];
      const int i = static_cast<int>(p % g.dims[0]), j = static_cast<int>(p / g.dims[0] % g.dims[1]),
                k = static_cast<int>(p / (static_cast<std::size_t>(g.dims[0]) * g.dims[1]));
      Vec3 x{g.origin.x + i * g.spacing.x, g.origin.y + j * g.spacing.y, g.origin.z + k * g.spacing.z};
      if (turning_zone_[m] < zone_poses.size() && !same(zone_poses[turning_zone_[m]])) {  // else it is where it was
        const RigidPose& z = zone_poses[turning_zone_[m]];
        const Vec3 world = pose.translation + apply(rot, x) - z.translation;
        const Rotation rz = rotation_of(z.attitude);
        x = {dot(Vec3{rz.r0.x, rz.r1.x, rz.r2.x}, world), dot(Vec3{rz.r0.y, rz.r1.y, rz.r2.y}, world),
             dot(Vec3{rz.r0.z, rz.r1.z, rz.r2.z}, world)};
      }
      std::tie(distance_[m], nearest_[m]) = buckets_->nearest(mesh_, x, turning_zone_[m]);
    }
    std::vector<double> best(distance_);
    if (exchange_) exchange_->min(best);
    for (std::size_t m = 0; m < nt; ++m) owner_[m] = distance_[m] < none && distance_[m] == best[m] ? rank : none;
    if (exchange_) exchange_->min(owner_);
    for (std::size_t m = 0; m < nt; ++m)
      if (owner_[m] == rank) write_values(turning_point_[m], nearest_[m], q, gas, rot, grad);
  }
  if (exchange_) exchange_->sum(values_);
}

}  // namespace flightsim::solver
