// SPDX-License-Identifier: MIT
#pragma once
// Serial flow solver: owns the fields and work arrays (allocated once, in the constructor),
// advances q^n -> q^{n+1} on a grid moved rigidly to the next pose.
//
// Unsteady residual (BDF, rigid cells so V is constant):
//   R*(q) = V (a0 q - a1 q^n + a2 q^{n-1}) / dt + R(q) = 0,
// solved in pseudo-time tau (DualTimeParams::inner) either by two-stage Runge-Kutta with local
// steps and the physical-time term treated point-implicitly (Melson, Sanetrik & Atkins 1993):
//   q^(s) = q^(0) - alpha_s dtau / V R*(q^(s-1)) / (1 + alpha_s a0 dtau / dt),
// or by matrix-free LU-SGS (time/lusgs.hpp): one residual and two sweeps an iteration, or by
// inexact Newton with FGMRES preconditioned by those sweeps (time/fgmres.hpp).
#include "assembly/cell_sources.hpp"
#include "assembly/gradient_limiter.hpp"
#include "assembly/least_squares.hpp"
#include "mesh/partition.hpp"
#include "assembly/residual.hpp"
#include "assembly/sliding_interface.hpp"
#include "assembly/wall_forces.hpp"
#include "mesh/mesh.hpp"
#include "motion/grid_geometry.hpp"
#include "parallel/exchange.hpp"
#include "time/dual_time.hpp"
#include "time/fgmres.hpp"
#include "time/multigrid.hpp"
#include "time/turned_start.hpp"

#include <optional>
#include <stdexcept>
#include <string>

namespace flightsim::solver {

// rho <= 0, p <= 0 or NaN in a cell: the run must stop (STYLE §3.5); what() names the cell.
// Thrown on every rank together (the check is collective); local() says whether the bad cell
// is on this rank (cell() is then its local index).
class NumericalBreakdown : public std::runtime_error {
 public:
  NumericalBreakdown(const std::string& what, CellIdx cell, bool local = true)
      : std::runtime_error(what), cell_(cell), local_(local) {}
  [[nodiscard]] CellIdx cell() const noexcept { return cell_; }
  [[nodiscard]] bool local() const noexcept { return local_; }

 private:
  CellIdx cell_;
  bool local_;
};

// The halo a partitioned run of this scheme needs (mesh/partition.hpp).
inline HaloDepth halo_depth_for(const SchemeParams& scheme) noexcept {
  return scheme.gradients == GradientScheme::least_squares_nodes ? HaloDepth::nodes : HaloDepth::faces;
}

// On a partition, `mesh` is the rank's local mesh (owned cells, then halo) and `exchange`
// connects the ranks; every public call that computes is then collective. Without an exchange
// the solver is serial and calls no MPI.
class FlowSolver {
 public:
  FlowSolver(const Mesh& mesh, const SchemeParams& scheme, const DualTimeParams& time, const BoundaryData& bc,
             Exchange* exchange = nullptr);

  // Initial condition and pose (before the first step).
  void set_pose(const RigidPose& pose);
  template <class F>  // F(x, y, z) -> Primitive at the current pose's cell centroids
  void set_state(F&& state_at) {
    for (CellIdx i = 0; i < mesh_.n_owned; ++i) scatter(q_, i, to_conserved(state_at(geo_.cx[i], geo_.cy[i], geo_.cz[i]), gas_));
    q_n_ = q_, q_nm1_ = q_;
    steps_ = 0;
  }

  // One physical step of size dt ending at pose `next` (pass the current pose for a fixed grid).
  InnerStats advance(double dt, const RigidPose& next);

  // Zones with motions of their own (Mesh::zones; e.g. rotors turning in the body zone): a pose
  // per zone, for the initial state and for each step. Zones that share nodes (meshed
  // conformal) must keep zone 0's pose; std::invalid_argument otherwise. One pose: all zones.
  void set_zone_poses(std::span<const RigidPose> zone_poses);
  InnerStats advance_zones(double dt, std::span<const RigidPose> next_zone_poses);
  [[nodiscard]] std::span<const RigidPose> zone_poses() const noexcept { return zone_poses_; }

  // Couples the mesh's sliding interfaces (interface_<R>_inner / _outer patches), each turning
  // about its rotor's axis; `conservative`: fluxes per overlap piece. Before set_state. Throws
  // MeshError for a bad interface. Collective on a partition (any rank count).
  void set_interfaces(std::span<const InterfaceAxis> axes, bool conservative);
  [[nodiscard]] const SlidingInterfaces* interfaces() const noexcept { return interfaces_ ? &*interfaces_ : nullptr; }

  // The spatial residual R(q) of the current state (fluxes out of each owned cell minus the
  // sources, no time term): sum over the cells = what crosses the outer boundary (conservation
  // checks). Collective.
  const Field5& steady_residual();

  // Volume sources (rotor models) for the following steps, held through their inner
  // iterations; replaces the previous set. Owned cells only. No allocation once grown.
  void set_sources(std::span<const CellSource> sources) { sources_.assign(sources.begin(), sources.end()); }
  [[nodiscard]] std::span<const CellSource> sources() const noexcept { return sources_; }
  [[nodiscard]] const GasParams& gas() const noexcept { return gas_; }

  // Pressure force and moment on every patch (zero for non-walls) from the current state, about
  // the centre of gravity cg (inertial frame). No allocation.
  std::span<const PatchForce> wall_forces(const Vec3& cg_inertial);
  // Each boundary face's force from the last wall_forces() (face f at f - faces.n_interior;
  // wall faces only, inertial frame): for sectional loads.
  [[nodiscard]] std::span<const Vec3> wall_face_forces() const noexcept { return face_forces_; }

  [[nodiscard]] const RigidPose& pose() const noexcept { return pose_; }
  [[nodiscard]] const Field5& conserved() const noexcept { return q_; }
  [[nodiscard]] const GridGeometry& geometry() const noexcept { return geo_; }
  [[nodiscard]] const Mesh& mesh() const noexcept { return mesh_; }
  [[nodiscard]] Primitive primitive(CellIdx i) const noexcept { return to_primitive(gather_conserved(q_, i), gas_); }
  [[nodiscard]] long steps() const noexcept { return steps_; }
  [[nodiscard]] const SchemeParams& scheme() const noexcept { return scheme_; }
  // Between steps: the MUSCL reconstruction of the following ones (e.g. first order while an
  // impulsive start settles, then the scheme's own). Gradients and halo depth stay as built.
  void set_reconstruction(Reconstruction r) noexcept { scheme_.reconstruction = r; }
  [[nodiscard]] Exchange* exchange() const noexcept { return exchange_; }
  // The inner iterations' coarse levels (DualTimeParams::multigrid_levels), or null.
  [[nodiscard]] const MultigridCorrection* multigrid() const noexcept { return multigrid_ ? &*multigrid_ : nullptr; }

  // Unlimited least-squares gradients of the current state (owned cells), e.g. for the
  // Q-criterion in output; held in the residual's work gradients, so valid until the next call
  // that computes. Collective; no allocation.
  const GradientField& state_gradients();

  // Everything a restart needs besides the mesh and parameters: q^{n-1} (q^n is conserved()),
  // the faces' last swept volumes (BDF2 GCL), the zones' poses and the step count. restore() after
  // construction continues bit for bit as if the run had not stopped.
  [[nodiscard]] const Field5& previous() const noexcept { return q_nm1_; }
  [[nodiscard]] std::span<const double> swept_volumes() const noexcept { return geo_.swept; }
  // zone_poses: one (the body's) or one per mesh zone, as set_zone_poses takes them.
  void restore(std::span<const RigidPose> zone_poses, long steps, const Field5& q_n, const Field5& q_nm1,
               std::span<const double> swept);

 private:
  // prim_ of owned cells from q (recording the first bad cell), then starts the halo exchange.
  void update_primitives(const Field5& q);
  // Gradients of owned cells (finishes the primitive exchange), limited if so configured, then
  // starts their halo exchange.
  void compute_gradients();
  // The same gradients for the walls' cells only (the loads read no others; the rest and the
  // halo are left stale until the next residual): compute_gradients' per-cell work, bit for bit.
  void wall_cell_gradients();
  // Breakdown: update_primitives records the first bad cell; these throw NumericalBreakdown on
  // every rank once any rank has one (check_breakdown reduces over the ranks itself).
  void throw_if_broken(bool anywhere);
  void check_breakdown();
  void start_exchange(PrimitiveField& f);
  void start_exchange(GradientField& f);
  void finish_exchange();
  // Interface ghost states from the cell states, or (with_gradients) the reconstructed ones.
  void refresh_interface_ghosts(bool with_gradients);
  void check_zone_poses(std::span<const RigidPose> zone_poses) const;
  // zone_poses_ and pose_ from one pose for all zones or one per zone (checked).
  void assign_zone_poses(std::span<const RigidPose> poses);
  // The inner iterations of one physical step (DualTimeParams::inner), from q_ to q_.
  void rk2_iterations(double dt, const BdfCoefficients& bdf, InnerStats& st);
  void lusgs_iterations(double dt, const BdfCoefficients& bdf, InnerStats& st);
  void newton_krylov_iterations(double dt, const BdfCoefficients& bdf, InnerStats& st);
  // The largest of 1, 1/2, ..., 1/256 (or 0) with q + lambda step positive in every cell.
  double admissible_fraction(const Field5& q, const Field5& step, CellIdx n);
  // Records inner iteration k's residual (res_, collective, throws on a breakdown anywhere);
  // true once it has dropped by the tolerance.
  bool note_inner_residual(int k, InnerStats& st);
  // res_ = R*(q) for the current step; returns the stats of the residual assembly.
  ResidualStats unsteady_residual(const Field5& q, const BdfCoefficients& bdf, double dt);

  const Mesh& mesh_;
  Exchange* exchange_;
  SchemeParams scheme_;
  DualTimeParams time_;
  BoundaryData bc_;
  GasParams gas_;
  GridGeometry geo_;
  Field5 q_, q_n_, q_nm1_, q_stage_, res_;
  PrimitiveField prim_;
  GradientField grad_, grad_lsq_;  // grad_lsq_: the corrected Green-Gauss scheme's only
  LsqMatrices lsq_;
  CellFaces cell_faces_;
  NodeStencil node_stencil_;  // least_squares_nodes only
  // newton_krylov only: FGMRES's vectors, the Newton step's residual and state, the perturbed state
  struct NewtonKrylovWork {
    FgmresWork krylov;
    Field5 residual, rhs, perturbed, step, sweep;
    PrimitiveField prim;
    std::vector<double> spectral;
    double typical_norm = 0.0;  // set on the first step
  };
  std::optional<NewtonKrylovWork> newton_;
  std::optional<MultigridCorrection> multigrid_;  // lusgs with multigrid_levels > 0
  void update_gradient_matrices();
  std::vector<double> spectral_, dtau_;
  std::vector<PatchForce> forces_;
  std::vector<Vec3> face_forces_;  // per boundary face
  std::vector<CellIdx> wall_cells_;  // owned cells with a wall face, ascending
  std::vector<CellSource> sources_;
  RigidPose pose_{};
  std::vector<RigidPose> zone_poses_;
  std::vector<ZoneTurn> zone_turns_;  // over the step being taken (time/turned_start.hpp)
  std::vector<bool> zone_shares_nodes_;
  std::string uncoupled_interface_;  // an interface patch of the mesh, until set_interfaces couples them
  std::optional<SlidingInterfaces> interfaces_;
  std::vector<Primitive> interface_ghost_;
  long steps_ = 0;
  struct BadCell {
    CellIdx cell;
    long step;
    Primitive values;
  };
  std::optional<BadCell> bad_;
};

}  // namespace flightsim::solver
