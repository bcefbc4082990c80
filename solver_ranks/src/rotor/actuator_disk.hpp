// SPDX-License-Identifier: MIT
#pragma once
// Blade-element actuator disk (issue 5): the rotor's blades, averaged over the azimuth, act on
// a slab of cells about the rotor plane. Each step the flow is sampled at radial x azimuthal
// stations (volume means over the station's cells, inertial velocity relative to the moving
// grid), section loads come from the polar (blade_element.hpp) with the rotor's collective and
// cyclic pitch, and each station's load goes, with opposite sign, into its cells in proportion
// to their volume. Station loads are time averages: B blades for dpsi / 2pi of each turn.
//
// Azimuth psi is 0 aft (the projection of -x body on the disk) and grows with the rotation;
// pitch theta(r, psi) = collective + twist (r/R - 0.75) / (1 - cutout)
//                      + cyclic_lateral cos psi + cyclic_longitudinal sin psi
// on rigid blades. A gimballed hub flaps instead: at zero hinge offset the quasi-steady flap
// beta(psi) = -cyclic_longitudinal cos psi + cyclic_lateral sin psi (a quarter turn behind the
// pitch) tilts the tip-path plane, so the blades see the collective and twist about the tilted
// plane, the thrust leans with it (cyclic_longitudinal > 0 leans it towards psi = 0, aft) and the
// hub passes on no moment but the torque. The slab stays where the shaft puts it (a tilt c
// moves the tips by R sin c, within the slab's cells for the few degrees a loop asks).
// The grid is the body's: a disk with a fixed axis finds its stations' cells once. A disk in a
// tilting nacelle (DiskRotor::tilt) turns its hub, axis and azimuth reference about the tilt
// line by the command's tilt, right-handed (as SpinningRotors turns a resolved rotor's zone),
// and finds its cells again whenever the tilt changes. Solver units throughout (lengths / L,
// speeds / c_inf).
#include "assembly/cell_sources.hpp"
#include "mesh/fields.hpp"
#include "mesh/mesh.hpp"
#include "motion/rigid_pose.hpp"
#include "motion/turning_zones.hpp"
#include "numerics/eos.hpp"
#include "parallel/exchange.hpp"
#include "rotor/airfoil_polar.hpp"

#include <optional>
#include <span>
#include <string>
#include <vector>

namespace flightsim::solver {

struct DiskRotor {
  std::string name;
  Vec3 hub;            // body axes, from the CG, at zero tilt
  Vec3 axis{0, 1, 0};  // unit thrust axis, at zero tilt
  int spin = 1;        // +1 counter-clockwise seen from the thrust side
  double radius = 0.0, root_cutout = 0.0;  // cutout as a fraction of the radius
  double root_chord = 0.0, tip_chord = 0.0, twist = 0.0;
  int blades = 0;
  bool gimballed = false;  // see the header comment; false: rigid blades
  const AirfoilPolar* polar = nullptr;
  std::optional<TiltLine> tilt{};  // the nacelle's tilt line (body axes); none: the axis is fixed
};

// Stations and slab; 0 picks from the cell size near the disk (logged by the caller).
struct DiskDiscretisation {
  int radial = 0, azimuthal = 0;
  double thickness = 0.0;
  bool tip_loss = true;
};

struct DiskCommand {
  double omega = 0.0;  // rad per solver time unit; positive turns the rotor its own `spin` way
  double collective = 0.0, cyclic_lateral = 0.0, cyclic_longitudinal = 0.0;
  double tilt = 0.0;   // nacelle tilt (rad) about the rotor's tilt line; ignored without one
  bool stopped = false;
};

// The body's motion (the grid's): grid velocity at body point x is V + R (omega x x).
struct BodyMotion {
  RigidPose pose;
  Vec3 velocity_inertial;
  Vec3 rates_body;
};

// Force and moment on the rotor (the air's reaction to the sources), body axes, moment about
// the CG: this rank's part, summing to the whole over ranks. The scalars are the whole rotor's.
struct RotorLoad {
  Vec3 force_body, moment_body;
  double thrust = 0.0;       // along the axis (a gimballed hub's: the tip-path plane's)
  double torque = 0.0;       // shaft torque the air resists with (positive when turning forwards)
  Vec3 inplane_body;         // force in the disk plane
  double mean_inflow = 0.0;  // area mean of the inflow u_p through the annulus (against the axis)
};

class ActuatorDisk {
 public:
  // Finds the stations' cells among the owned cells of `mesh` (body-frame centroids), which must
  // outlive the disk (a tilting disk finds them again). Collective.
  ActuatorDisk(const DiskRotor& rotor, const DiskDiscretisation& d, const Mesh& mesh, Exchange* exchange);

  // Moves the disk to nacelle tilt `tilt` (rad) and finds its cells there; nothing when the tilt
  // is unchanged or the rotor has no tilt line. Collective (every rank gets the same command).
  // Throws std::runtime_error when no cell centre lies in the slab at that tilt.
  void tilt_to(double tilt);

  // Tilts to cmd.tilt, samples q (owned cells), appends this rank's sources to `out` and
  // returns its load. Collective (one sum of 5 numbers per station). No allocation once `out`
  // has grown and while the tilt holds.
  RotorLoad evaluate(const DiskCommand& cmd, const Field5& q, const GasParams& gas, const BodyMotion& motion,
                     std::vector<CellSource>& out);

  // evaluate() in two halves (after tilt_to), so that several disks share one reduction: sample() fills
  // station_sums() with this rank's volume sums, the caller sums them over the ranks in place,
  // then loads() computes the rest (q as sampled).
  void sample(const Field5& q, const GasParams& gas);
  [[nodiscard]] std::span<double> station_sums() noexcept { return sums_; }
  RotorLoad loads(const DiskCommand& cmd, const Field5& q, const GasParams& gas, const BodyMotion& motion,
                  std::vector<CellSource>& out);

  [[nodiscard]] const DiskRotor& rotor() const noexcept { return rotor_; }
  // Where the disk is now, body axes: its hub, unit thrust axis and nacelle tilt (rad).
  [[nodiscard]] const Vec3& hub() const noexcept { return hub_; }
  [[nodiscard]] const Vec3& axis() const noexcept { return axis_; }
  [[nodiscard]] double tilt() const noexcept { return tilt_; }
  [[nodiscard]] int radial_stations() const noexcept { return n_r_; }
  [[nodiscard]] int azimuthal_stations() const noexcept { return n_psi_; }
  [[nodiscard]] double thickness() const noexcept { return thickness_; }
  [[nodiscard]] std::size_t global_cells() const noexcept { return global_cells_; }
  // Stations without a cell of their own, sampled and loaded through their ring or the disk.
  [[nodiscard]] int borrowed_stations() const noexcept { return borrowed_; }

 private:
  enum class Set : unsigned char { own, ring, disk };
  struct DiskCell {
    CellIdx cell;
    int station;
    double volume;
  };

  // Finds the slab's cells and each station's set at tilt `tilt`. Collective.
  void place(double tilt);

  DiskRotor rotor_;  // as given, at zero tilt (axis normalised)
  bool tip_loss_ = true;
  const Mesh* mesh_;
  Exchange* exchange_;
  int n_r_ = 0, n_psi_ = 0, borrowed_ = 0;
  double thickness_ = 0.0, dr_ = 0.0, dpsi_ = 0.0;
  std::size_t global_cells_ = 0;
  double tilt_ = 0.0;
  Vec3 hub_, axis_;   // at the current tilt
  Vec3 e1_0_, e2_0_;  // disk plane at zero tilt: e1 aft, e2 = axis x e1
  Vec3 e1_, e2_;      // at the current tilt; a blade at psi points along cos psi e1 + spin sin psi e2
  std::vector<DiskCell> cells_;          // owned cells in the slab
  std::vector<Set> set_;                 // per station
  std::vector<double> set_volume_;       // global volume of each station's set
  std::vector<double> local_fraction_;   // this rank's share of each station's set volume
  std::vector<double> sums_;             // 5 per station: V, V rho, V u, V v, V w
  std::vector<double> ring_sums_;        // 5 per ring
  std::vector<Vec3> station_force_body_; // on the rotor
  std::vector<Vec3> ring_density_;       // borrowed stations' force on the air per volume: per ring, then the disk
  std::vector<double> volume_;           // place(): station volumes over ranks, their count, this rank's
  std::vector<double> ring_, ring_local_;  // place(): per ring, over ranks and this rank's
};

}  // namespace flightsim::solver
