// SPDX-License-Identifier: MIT
#pragma once
// Samples the flow onto a regular lattice in body axes for the viewer (issue 8, field_slice):
// each lattice point takes the values of the cell whose centre is nearest (over all ranks;
// ties to the lower rank), found once since the grid is the body's. Points in a zone that
// turns in the body (a resolved rotor, a nacelle) are found again among that zone's cells at
// each sample where the zone is off the body's pose, at their place in the zone's own frame,
// so the picture turns with the blades (nearest centres by k-d tree). Rank r then holds the
// whole lattice summed over ranks and publishes its slab of z-planes (slab()). Values: speed
// and u, v, w of the air in the inertial frame, u v w in body axes, p, and the Q-criterion
// from the cell's velocity gradient, all in solver units.
#include "mesh/fields.hpp"
#include "mesh/mesh.hpp"
#include "motion/rigid_pose.hpp"
#include "numerics/eos.hpp"
#include "parallel/exchange.hpp"

#include <array>
#include <map>
#include <memory>
#include <span>
#include <string>
#include <vector>

namespace flightsim::solver {

struct LatticeGeometry {
  Vec3 origin;                 // solver units, body axes
  Vec3 spacing;
  std::array<int, 3> dims{};   // x fastest, then y, then z
  [[nodiscard]] std::size_t size() const noexcept {
    return static_cast<std::size_t>(dims[0]) * dims[1] * dims[2];
  }
};

// A plane one point thick, normal to body axis `normal_axis` at `offset`, over the volume's
// extent in the other two axes with `dims` points along them (in x, y, z order).
[[nodiscard]] LatticeGeometry plane_lattice(const LatticeGeometry& volume, int normal_axis, double offset,
                                            std::array<int, 2> dims);

class NearestCentre;  // sampling/nearest_centre.hpp

class LatticeSampler {
 public:
  static constexpr std::array<const char*, 6> quantities{"speed", "u", "v", "w", "p", "q_criterion"};

  // Collective (two reductions over the lattice).
  LatticeSampler(const Mesh& mesh, const LatticeGeometry& g, Exchange* exchange);

  // Fills values() for the whole lattice (quantity-major: values()[q * size + point]).
  // `grad`: the owned cells' gradients of the primitives (inertial). `zone_poses`: one per
  // mesh zone (FlowSolver::zone_poses()), or empty when no zone moves in the body's. Collective.
  void sample(const Field5& q, const GasParams& gas, const RigidPose& pose, const GradientField& grad,
              std::span<const RigidPose> zone_poses = {});

  [[nodiscard]] const std::vector<double>& values() const noexcept { return values_; }
  [[nodiscard]] const LatticeGeometry& geometry() const noexcept { return geometry_; }
  // This rank's slab of z-planes [begin, end) for publishing.
  [[nodiscard]] std::array<int, 2> slab() const noexcept { return slab_; }

 private:
  LatticeGeometry geometry_;
  Exchange* exchange_;
  const Mesh& mesh_;
  std::vector<std::uint32_t> point_;  // lattice points this rank owns (in the body's zone)
  std::vector<CellIdx> cell_;         // and their cells
  std::vector<std::uint32_t> turning_point_;  // points in other zones (every rank), and their zones
  std::vector<ZoneIdx> turning_zone_;
  std::vector<ZoneIdx> turning_zones_;        // the distinct ones
  bool searched_at_body_ = false;             // the last search found every such zone at the body's pose
  std::vector<double> values_;
  std::vector<double> distance_, owner_;      // per turning point, scratch of sample()
  std::vector<CellIdx> nearest_;
  std::array<int, 2> slab_{};
  std::map<ZoneIdx, std::shared_ptr<const NearestCentre>> zone_centres_;  // the turning zones' owned cells
  void write_values(std::size_t p, CellIdx c, const Field5& q, const GasParams& gas, const Rotation& rot,
                    const GradientField& grad);
};

}  // namespace flightsim::solver
