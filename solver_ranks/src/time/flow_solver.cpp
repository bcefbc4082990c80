// SPDX-License-Identifier: MIT
#include "time/flow_solver.hpp"

#include "time/lusgs.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace flightsim::solver {

FlowSolver::FlowSolver(const Mesh& mesh, const SchemeParams& scheme, const DualTimeParams& time,
                       const BoundaryData& bc, Exchange* exchange)
    : mesh_(mesh),
      exchange_(exchange),
      scheme_(scheme),
      time_(time),
      bc_(bc),
      gas_{scheme.roe.gamma},
      geo_(make_static_geometry(mesh)),
      q_(mesh.n_cells()),
      q_n_(mesh.n_cells()),
      q_nm1_(mesh.n_cells()),
      q_stage_(mesh.n_cells()),
      res_(mesh.n_cells()),
      prim_(mesh.n_cells()),
      grad_(mesh.n_cells()),
      grad_lsq_(scheme.gradients == GradientScheme::green_gauss_lsq_corrected ? mesh.n_cells() : 0),
      lsq_(mesh.n_cells(), mesh.faces.n_interior),
      cell_faces_(mesh, geo_),
      node_stencil_(scheme.gradients == GradientScheme::least_squares_nodes ? NodeStencil(mesh) : NodeStencil()),
      spectral_(mesh.n_cells()),
      dtau_(mesh.n_cells()),
      forces_(mesh.patches.size()),
      face_forces_(mesh.faces.owner.size() - mesh.faces.n_interior),
      zone_poses_(std::max<std::size_t>(1, mesh.zones.size())),
      zone_turns_(zone_poses_.size()),
      zone_shares_nodes_(zone_poses_.size(), false) {
  if (time.inner == InnerScheme::newton_krylov) {
    const CellIdx n = mesh.n_cells();
    newton_.emplace(NewtonKrylovWork{FgmresWork(time.krylov_vectors, n), Field5(n), Field5(n), Field5(n), Field5(n), Field5(n),
                                     PrimitiveField(n), std::vector<double>(n)});
  }
  if (time.inner == InnerScheme::lusgs && time.multigrid_levels > 0)
    multigrid_.emplace(mesh_, cell_faces_, time.multigrid_levels);
  update_gradient_matrices();
  for (CellIdx c = 0; c < mesh_.n_cells() && !mesh_.node_zone.empty(); ++c)
    for (std::uint32_t k = mesh_.cells.node_offset[c]; k < mesh_.cells.node_offset[c + 1]; ++k)
      if (mesh_.node_zone[mesh_.cells.nodes[k]] == shared_zone_node) zone_shares_nodes_[mesh_.cells.zone[c]] = true;
  for (const Patch& p : mesh_.patches)
    if (p.kind == BoundaryKind::interface && uncoupled_interface_.empty()) uncoupled_interface_ = p.name;
  for (const Patch& p : mesh_.patches)
    if (p.kind == BoundaryKind::wall)
      for (FaceIdx f = p.begin; f < p.end; ++f)
        if (mesh_.faces.owner[f] < mesh_.n_owned) wall_cells_.push_back(mesh_.faces.owner[f]);
  std::sort(wall_cells_.begin(), wall_cells_.end());
  wall_cells_.erase(std::unique(wall_cells_.begin(), wall_cells_.end()), wall_cells_.end());
}

void FlowSolver::set_interfaces(std::span<const InterfaceAxis> axes, bool conservative) {
  interfaces_.emplace(mesh_, axes, conservative, exchange_);
  if (interfaces_->empty()) {
    interfaces_.reset();
    return;
  }
  interface_ghost_.assign(mesh_.n_faces() - mesh_.faces.n_interior, Primitive{});
  bc_.interface_ghost = interface_ghost_;
  bc_.n_interior = mesh_.faces.n_interior;
  bc_.interface_fluxes_by_piece = conservative;
  interfaces_->update(zone_poses_, geo_);
}

void FlowSolver::refresh_interface_ghosts(bool with_gradients) {
  if (interfaces_) interfaces_->fill_ghosts(geo_, prim_, with_gradients ? &grad_ : nullptr, interface_ghost_);
}

void FlowSolver::check_zone_poses(std::span<const RigidPose> poses) const {
  if (poses.size() != zone_poses_.size())
    throw std::invalid_argument("expected " + std::to_string(zone_poses_.size()) + " zone poses, got " +
                                std::to_string(poses.size()));
  for (std::size_t z = 1; z < poses.size(); ++z)
    if (zone_shares_nodes_[z] && !same_pose(poses[z], poses[0]))
      throw std::invalid_argument("zone \"" + mesh_.zones[z] + "\" shares nodes with another zone (meshed conformal) " +
                                  "and cannot move apart from zone \"" + mesh_.zones[0] + "\"");
}

void FlowSolver::assign_zone_poses(std::span<const RigidPose> poses) {
  if (poses.size() == 1) {
    std::fill(zone_poses_.begin(), zone_poses_.end(), poses[0]);
  } else {
    check_zone_poses(poses);
    std::copy(poses.begin(), poses.end(), zone_poses_.begin());
  }
  pose_ = zone_poses_[0];
}

void FlowSolver::set_zone_poses(std::span<const RigidPose> zone_poses) {
  assign_zone_poses(zone_poses);
  place_zones_at_poses(mesh_, zone_poses, geo_);  // one pose: the single-pose path, bit for bit
  geo_.nodes_prev = geo_.nodes;
  cell_faces_.update_offsets(geo_);
  if (multigrid_) multigrid_->update_geometry(geo_);
  for (double& v : geo_.vn_grid) v = 0.0;
  for (double& v : geo_.swept) v = 0.0;
  for (double& v : geo_.swept_prev) v = 0.0;
  update_gradient_matrices();
  if (interfaces_) interfaces_->update(zone_poses_, geo_);
}

void FlowSolver::set_pose(const RigidPose& pose) { set_zone_poses(std::span<const RigidPose>(&pose, 1)); }

void FlowSolver::restore(std::span<const RigidPose> zone_poses, long steps, const Field5& q_n, const Field5& q_nm1,
                         std::span<const double> swept) {
  set_zone_poses(zone_poses);
  q_ = q_n, q_n_ = q_n, q_nm1_ = q_nm1;
  std::copy(swept.begin(), swept.end(), geo_.swept.begin());
  steps_ = steps;
}

void FlowSolver::start_exchange(PrimitiveField& f) {
  if (exchange_) exchange_->start(std::span<Primitive>(f.q));
}
void FlowSolver::start_exchange(GradientField& f) {
  if (exchange_) exchange_->start(std::span<PrimitiveGradient>(f.g));
}
void FlowSolver::finish_exchange() {
  if (exchange_) exchange_->finish();
}

void FlowSolver::update_gradient_matrices() {
  if (scheme_.gradients == GradientScheme::least_squares_nodes)
    update_lsq_matrices(mesh_, geo_, node_stencil_, lsq_);
  else
    update_lsq_matrices(mesh_, geo_, lsq_);
}

void FlowSolver::compute_gradients() {
  const bool limited = scheme_.reconstruction == Reconstruction::limited;
  const FaceIdx inner = mesh_.faces.n_inner, interior = mesh_.faces.n_interior;
  switch (scheme_.gradients) {
    case GradientScheme::green_gauss:
      finish_exchange();
      green_gauss_gradients(mesh_, geo_, prim_, bc_, gas_, nullptr, grad_);
      break;
    case GradientScheme::least_squares:  // faces between owned cells while the halo travels
    case GradientScheme::least_squares_nodes:
      if (scheme_.gradients == GradientScheme::least_squares) {
        grad_.fill_zero();
        lsq_add_interior(mesh_, lsq_, prim_, 0, inner, grad_);
        finish_exchange();
        lsq_add_interior(mesh_, lsq_, prim_, inner, interior, grad_);
      } else {
        finish_exchange();
        lsq_add_stencil(mesh_, geo_, node_stencil_, prim_, grad_);
      }
      lsq_add_boundary(mesh_, geo_, prim_, bc_, gas_, grad_);
      if (limited) {  // the limiter solves as it goes
        limit_gradients(mesh_, geo_, prim_, bc_, gas_, cell_faces_, scheme_.limiter, grad_, &lsq_);
        start_exchange(grad_);
        return;
      }
      lsq_solve(mesh_, lsq_, grad_);
      break;
    case GradientScheme::green_gauss_lsq_corrected:
      finish_exchange();
      least_squares_gradients(mesh_, geo_, lsq_, prim_, bc_, gas_, grad_lsq_);
      start_exchange(grad_lsq_);
      finish_exchange();
      green_gauss_gradients(mesh_, geo_, prim_, bc_, gas_, &grad_lsq_, grad_);
      break;
  }
  if (limited) limit_gradients(mesh_, geo_, prim_, bc_, gas_, cell_faces_, scheme_.limiter, grad_);
  start_exchange(grad_);
}

void FlowSolver::wall_cell_gradients() {
  const bool nodes = scheme_.gradients == GradientScheme::least_squares_nodes;
  if (!nodes && scheme_.gradients != GradientScheme::least_squares) {  // Green-Gauss: neighbours' gradients too
    compute_gradients();
    finish_exchange();
    return;
  }
  finish_exchange();
  lsq_sums_of_cells(mesh_, geo_, lsq_, cell_faces_, nodes ? &node_stencil_ : nullptr, prim_, bc_, gas_, wall_cells_, grad_);
  if (scheme_.reconstruction == Reconstruction::limited)
    limit_gradients_of_cells(mesh_, geo_, prim_, bc_, gas_, cell_faces_, scheme_.limiter, wall_cells_, grad_, &lsq_);
  else
    lsq_solve_cells(lsq_, wall_cells_, grad_);
}

const GradientField& FlowSolver::state_gradients() {
  update_primitives(q_);
  finish_exchange();
  refresh_interface_ghosts(false);
  bad_.reset();  // output shows a failed state as it is
  // Into the residual's work gradients: every residual evaluation computes them afresh.
  if (scheme_.gradients == GradientScheme::least_squares_nodes) {
    lsq_add_stencil(mesh_, geo_, node_stencil_, prim_, grad_);
    lsq_add_boundary_and_solve(mesh_, geo_, lsq_, prim_, bc_, gas_, grad_);
  } else {
    least_squares_gradients(mesh_, geo_, lsq_, prim_, bc_, gas_, grad_);
  }
  return grad_;
}

std::span<const PatchForce> FlowSolver::wall_forces(const Vec3& cg_inertial) {
  update_primitives(q_);
  finish_exchange();  // compute_gradients finds the halo primitives in place
  check_breakdown();
  refresh_interface_ghosts(false);
  if (scheme_.reconstruction != Reconstruction::first_order) wall_cell_gradients();
  solver::wall_forces(mesh_, geo_, prim_, grad_, bc_, scheme_, pose_, cg_inertial, forces_, face_forces_);
  return forces_;
}

void FlowSolver::update_primitives(const Field5& q) {
  for (CellIdx i = 0; i < mesh_.n_owned; ++i) {
    const Primitive w = to_primitive(gather_conserved(q, i), gas_);
    if (!(w.rho > 0.0) || !(w.p > 0.0) || !std::isfinite(w.u + w.v + w.w)) {
      if (!bad_) bad_ = BadCell{i, steps_ + 1, w};  // the first one; prim_ keeps its last good value
      continue;
    }
    scatter(prim_, i, w);
  }
  start_exchange(prim_);
}

void FlowSolver::throw_if_broken(bool anywhere) {
  if (!anywhere) return;
  std::ostringstream s;
  if (bad_) {
    const CellIdx c = bad_->cell;
    const Primitive& w = bad_->values;
    s << "numerical breakdown at step " << bad_->step << " in cell " << mesh_.cells.global_id[c] << " (element "
      << mesh_.cells.gmsh_tag[c] << ") at (" << geo_.cx[c] << ", " << geo_.cy[c] << ", " << geo_.cz[c] << "): rho "
      << w.rho << ", u (" << w.u << ", " << w.v << ", " << w.w << "), p " << w.p;
    if (exchange_) s << " (rank " << exchange_->rank() << ")";
  } else {
    s << "numerical breakdown at step " << steps_ + 1 << " on another rank";
  }
  const CellIdx cell = bad_ ? bad_->cell : 0;
  const bool here = bad_.has_value();
  bad_.reset();
  throw NumericalBreakdown(s.str(), cell, here);
}

void FlowSolver::check_breakdown() {
  const bool here = bad_.has_value();
  throw_if_broken(exchange_ ? exchange_->any(here) : here);
}

const Field5& FlowSolver::steady_residual() {
  (void)unsteady_residual(q_, BdfCoefficients{0.0, 0.0, 0.0}, 1.0);
  finish_exchange();
  return res_;
}

ResidualStats FlowSolver::unsteady_residual(const Field5& q, const BdfCoefficients& bdf, double dt) {
  update_primitives(q);
  const bool second = scheme_.reconstruction != Reconstruction::first_order;
  refresh_interface_ghosts(false);  // owned cells only: the halo may still be in flight
  if (second) compute_gradients();
  if (second) refresh_interface_ghosts(true);
  // Faces between owned cells while the last exchange (primitives or gradients) is in flight.
  const FaceIdx inner = mesh_.faces.n_inner, interior = mesh_.faces.n_interior;
  clear_residual(res_, spectral_);
  ResidualStats stats = add_interior_fluxes(mesh_, geo_, prim_, grad_, scheme_, 0, inner, res_, spectral_);
  finish_exchange();
  stats.first_order_faces +=
      add_interior_fluxes(mesh_, geo_, prim_, grad_, scheme_, inner, interior, res_, spectral_).first_order_faces;
  stats.first_order_faces += add_boundary_fluxes(mesh_, geo_, prim_, grad_, bc_, scheme_, res_, spectral_).first_order_faces;
  if (interfaces_ && interfaces_->conservative())
    interfaces_->add_piece_fluxes(scheme_, res_, spectral_);
  for (const CellSource& src : sources_) {
    res_.c[1][src.cell] -= src.momentum.x;
    res_.c[2][src.cell] -= src.momentum.y;
    res_.c[3][src.cell] -= src.momentum.z;
    res_.c[4][src.cell] -= src.energy;
  }
  for (int k = 0; k < 5; ++k) {
    const auto& qk = q.c[k];
    const auto& qn = q_n_.c[k];
    const auto& qm = q_nm1_.c[k];
    auto& rk = res_.c[k];
    for (CellIdx i = 0; i < mesh_.n_owned; ++i)
      rk[i] += geo_.volume[i] * (bdf.a0 * qk[i] - bdf.a1 * qn[i] + bdf.a2 * qm[i]) / dt;
  }
  return stats;
}

bool FlowSolver::note_inner_residual(int k, InnerStats& st) {
  // One reduction per inner iteration: the residual, the cell count and the breakdown flag of
  // the evaluations since the last one (a bad cell keeps its last good primitives until then).
  const CellIdx n = mesh_.n_owned;
  double sums[3] = {0.0, static_cast<double>(n), bad_ ? 1.0 : 0.0};
  for (CellIdx i = 0; i < n; ++i) {
    const double r = res_.c[0][i] / geo_.volume[i];
    sums[0] += r * r;
  }
  if (exchange_) exchange_->sum(sums);
  throw_if_broken(sums[2] > 0.0);
  const double rms = std::sqrt(sums[0] / sums[1]);
  if (k == 0) st.residual_first = rms;
  st.residual_last = rms;
  st.iterations = k + 1;
  return k > 0 && rms <= time_.tolerance * st.residual_first;
}

void FlowSolver::rk2_iterations(double dt, const BdfCoefficients& bdf, InnerStats& st) {
  const CellIdx n = mesh_.n_owned;
  const double alpha[2] = {time_.rk_alpha1, 1.0};
  for (int k = 0; k < time_.max_inner; ++k) {
    std::swap(q_stage_, q_);  // q^(0); stage 0 overwrites every owned cell of q_
    for (int s = 0; s < 2; ++s) {
      st.first_order_faces += unsteady_residual(s == 0 ? q_stage_ : q_, bdf, dt).first_order_faces;
      if (s == 0) {
        if (note_inner_residual(k, st)) {
          std::swap(q_stage_, q_);  // back to the last iterate
          return;
        }
        for (CellIdx i = 0; i < n; ++i) dtau_[i] = time_.cfl * geo_.volume[i] / spectral_[i];
      }
      for (int c = 0; c < 5; ++c) {
        const auto& q0 = q_stage_.c[c];
        const auto& r = res_.c[c];
        auto& q = q_.c[c];
        for (CellIdx i = 0; i < n; ++i) {
          const double damp = 1.0 + alpha[s] * bdf.a0 * dtau_[i] / dt;
          q[i] = q0[i] - alpha[s] * dtau_[i] / geo_.volume[i] * r[i] / damp;
        }
      }
    }
  }
}

void FlowSolver::lusgs_iterations(double dt, const BdfCoefficients& bdf, InnerStats& st) {
  const CellIdx n = mesh_.n_owned;
  const LusgsParams prm{.cfl = time_.cfl, .a0_over_dt = bdf.a0 / dt, .omega = time_.lusgs_omega, .gas = gas_};
  Field5& dq = q_stage_;  // work storage: RK2's stage state is not needed here
  for (int k = 0; k < time_.max_inner; ++k) {
    st.first_order_faces += unsteady_residual(q_, bdf, dt).first_order_faces;  // prim_ is then q_'s
    if (note_inner_residual(k, st)) return;
    if (multigrid_) {  // the coarse-grid correction, then the sweeps smooth what it leaves
      multigrid_->correct(res_, bc_, scheme_.roe, prm, q_);
      st.first_order_faces += unsteady_residual(q_, bdf, dt).first_order_faces;
    }
    lusgs_update(mesh_, geo_, cell_faces_, prim_, spectral_, res_, prm, dq);
    for (int c = 0; c < 5; ++c)
      for (CellIdx i = 0; i < n; ++i) q_.c[c][i] += dq.c[c][i];
  }
}

double FlowSolver::admissible_fraction(const Field5& q, const Field5& step, CellIdx n) {
  // Halved until every cell keeps a positive density and pressure (a limited scheme's
  // finite-difference Jacobian can point far off); 0 after 8 halvings. Collective.
  double lambda = 1.0;
  for (int halvings = 0; halvings <= 8; ++halvings, lambda *= 0.5) {
    bool bad = false;
    for (CellIdx i = 0; i < n && !bad; ++i) {
      const Conserved t{q.c[0][i] + lambda * step.c[0][i], q.c[1][i] + lambda * step.c[1][i],
                        q.c[2][i] + lambda * step.c[2][i], q.c[3][i] + lambda * step.c[3][i],
                        q.c[4][i] + lambda * step.c[4][i]};
      const Primitive p = to_primitive(t, gas_);
      bad = !admissible(p);
    }
    if (!(exchange_ ? exchange_->any(bad) : bad)) return lambda;
  }
  return 0.0;
}

void FlowSolver::newton_krylov_iterations(double dt, const BdfCoefficients& bdf, InnerStats& st) {
  // Inexact Newton on R*(q) = 0: J dq = -R* solved by FGMRES to a drop of 0.1 (Eisenstat-Walker's
  // fixed forcing term), J w by a finite difference of the residual, preconditioned by one
  // LU-SGS sweep pair at the Newton state (Luo, Baum & Loehner 1998 pair GMRES with the same
  // sweeps). At the flights' acoustic CFL numbers (c dt / h in the hundreds) the sweeps alone damp
  // the long pressure waves slowly and the Krylov space takes them: fewer residuals for a
  // differentiable residual. Limited, the finite-difference Jacobian is not the residual's and
  // it does not pay (solver_ranks/README.md, "Inner solvers").
  const CellIdx n = mesh_.n_owned;
  NewtonKrylovWork& w = *newton_;
  const LusgsParams prm{.cfl = time_.cfl, .a0_over_dt = bdf.a0 / dt, .omega = time_.lusgs_omega, .gas = gas_};
  auto dot = [&](const Field5& a, const Field5& b) {
    double s[1] = {0.0};
    for (int c = 0; c < 5; ++c)
      for (CellIdx i = 0; i < n; ++i) s[0] += a.c[c][i] * b.c[c][i];
    if (exchange_) exchange_->sum(s);
    return s[0];
  };
  if (w.typical_norm == 0.0) {  // |q| with every component of order one (solver units), over all ranks
    double cells[1] = {static_cast<double>(n)};
    if (exchange_) exchange_->sum(cells);
    w.typical_norm = std::sqrt(5.0 * cells[0]);
  }
  // The sweeps take flux differences F(q + dq) - F(q), so they see v at a thousandth of the
  // Newton residual's size (where they are nearly linear: at its full size some cells' moved
  // states were no states on the sphere mesh; a unit vector is no increment at all), and z is
  // scaled back.
  double rhs_norm = 1.0;
  auto precondition = [&](const Field5& v, Field5& z) {
    for (int c = 0; c < 5; ++c)
      for (CellIdx i = 0; i < n; ++i) w.perturbed.c[c][i] = rhs_norm * v.c[c][i];
    lusgs_update(mesh_, geo_, cell_faces_, w.prim, w.spectral, w.perturbed, prm, w.sweep);  // sweep = -M^-1 (rhs_norm v)
    for (int c = 0; c < 5; ++c)
      for (CellIdx i = 0; i < n; ++i) z.c[c][i] = -w.sweep.c[c][i] / rhs_norm;
  };
  auto apply = [&](const Field5& z, Field5& out) {
    const double eps = 1e-7 * w.typical_norm / std::max(std::sqrt(dot(z, z)), 1e-300);
    for (int c = 0; c < 5; ++c)
      for (CellIdx i = 0; i < n; ++i) w.perturbed.c[c][i] = q_.c[c][i] + eps * z.c[c][i];
    st.first_order_faces += unsteady_residual(w.perturbed, bdf, dt).first_order_faces;
    for (int c = 0; c < 5; ++c)
      for (CellIdx i = 0; i < n; ++i) out.c[c][i] = (res_.c[c][i] - w.residual.c[c][i]) / eps;
  };
  for (int k = 0; k < time_.max_inner; ++k) {
    st.first_order_faces += unsteady_residual(q_, bdf, dt).first_order_faces;
    if (note_inner_residual(k, st)) return;
    for (int c = 0; c < 5; ++c)
      for (CellIdx i = 0; i < n; ++i) w.residual.c[c][i] = res_.c[c][i], w.rhs.c[c][i] = -res_.c[c][i];
    std::copy(prim_.q.begin(), prim_.q.end(), w.prim.q.begin());  // the preconditioner's state
    std::copy(spectral_.begin(), spectral_.end(), w.spectral.begin());
    rhs_norm = 1e-3 * std::sqrt(dot(w.rhs, w.rhs));
    st.krylov_vectors += fgmres(w.rhs, n, 0.1, apply, precondition, dot, w.krylov, w.step).vectors;
    const double lambda = admissible_fraction(q_, w.step, n);
    for (int c = 0; c < 5 && lambda > 0.0; ++c)
      for (CellIdx i = 0; i < n; ++i) q_.c[c][i] += lambda * w.step.c[c][i];
  }
}

InnerStats FlowSolver::advance(double dt, const RigidPose& next) {
  return advance_zones(dt, std::span<const RigidPose>(&next, 1));
}

InnerStats FlowSolver::advance_zones(double dt, std::span<const RigidPose> next) {
  // Interface faces without their coupling would take their own state as ghost: a wall of
  // sorts, silently. Until the flight path couples them (set_interfaces), refuse.
  if (!interfaces_ && !uncoupled_interface_.empty())
    throw std::invalid_argument("the mesh has sliding interface \"" + uncoupled_interface_ +
                                "\" but the solver was not given its rotors (set_interfaces); flights on sliding "
                                "meshes are not supported yet");
  if (next.size() != 1) check_zone_poses(next);
  for (std::size_t z = 0; z < zone_turns_.size(); ++z)  // before the poses move on
    zone_turns_[z] = zone_turn(zone_poses_[z].attitude, next[next.size() == 1 ? 0 : z].attitude);
  assign_zone_poses(next);
  if (time_.turned_start) turn_disturbances_with_zones(mesh_.cells.zone, mesh_.n_owned, zone_turns_, bc_.freestream, q_);
  const BdfCoefficients bdf = (time_.second_order_time && steps_ > 0) ? bdf2 : bdf1;
  move_zones_to_poses(mesh_, next, dt, bdf, geo_);
  cell_faces_.update_offsets(geo_);
  if (multigrid_) multigrid_->update_geometry(geo_);
  if (interfaces_) interfaces_->update(zone_poses_, geo_);
  if (scheme_.gradients != GradientScheme::green_gauss) update_gradient_matrices();
  InnerStats st;
  if (time_.inner == InnerScheme::lusgs)
    lusgs_iterations(dt, bdf, st);
  else if (time_.inner == InnerScheme::newton_krylov)
    newton_krylov_iterations(dt, bdf, st);
  else
    rk2_iterations(dt, bdf, st);
  update_primitives(q_);  // the new state must be valid too
  finish_exchange();
  check_breakdown();
  q_nm1_ = q_n_;
  q_n_ = q_;
  ++steps_;
  return st;
}

}  // namespace flightsim::solver
