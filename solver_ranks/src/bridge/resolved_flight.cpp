// SPDX-License-Identifier: MIT
#include "bridge/resolved_flight.hpp"

#include "assembly/sliding_interface.hpp"

#include <algorithm>
#include <cmath>
#include <tuple>

namespace flightsim::solver {

namespace {

Vec3 vec(const scenario::Vec3& v, double scale = 1.0) { return {scale * v[0], scale * v[1], scale * v[2]}; }

std::vector<ResolvedRotor> resolved_rotors(const scenario::Aircraft& ac, double l) {
  std::vector<ResolvedRotor> out;
  for (const scenario::RotorSpec& r : ac.rotors) {
    const Vec3 axis = vec(r.axis);
    out.push_back({r.name, vec(r.hub_m, l), (1.0 / norm(axis)) * axis, r.spin >= 0 ? 1 : -1});
  }
  return out;
}

// Each rotor's turn and, for a tilting one, its nacelle's tilt line (solver units).
std::vector<RotorTurn> turns_of(const scenario::Aircraft& ac, std::span<const ResolvedRotor> rotors, double l) {
  std::vector<RotorTurn> out;
  for (std::size_t i = 0; i < rotors.size(); ++i) {
    const ResolvedRotor& r = rotors[i];
    out.push_back({r.name, r.hub, r.axis, r.spin, 0.0});
    if (const auto& t = ac.rotors[i].tilt) out.back().tilt = TiltLine{vec(t->pivot_m, l), (1.0 / norm(vec(t->axis))) * vec(t->axis)};
  }
  return out;
}

}  // namespace

int resolved_substeps(const scenario::Scenario& s) {
  const scenario::ResolvedRotorConfig& c = s.solver.resolved;
  if (c.substeps > 0) return c.substeps;
  double turn_deg = 0.0;  // of the fastest rotor in one flight step, with a margin for control
  for (const scenario::RotorSpec& r : s.aircraft.rotors)
    turn_deg = std::max(turn_deg, 1.25 * std::abs(r.hover_rpm) * 6.0 * s.time.dt_s);
  return std::max(1, static_cast<int>(std::ceil(turn_deg / c.turn_per_substep_deg)));
}

ResolvedFlight::ResolvedFlight(const scenario::Scenario& s, const ReferenceScales& scales, FlowRun& run,
                               const RigidPose& body)
    : run_(run),
      rotors_(resolved_rotors(s.aircraft, scales.length_to_nondim(1.0))),
      turns_(turns_of(s.aircraft, rotors_, scales.length_to_nondim(1.0))),
      spinning_(run.mesh(), turns_),
      substeps_(resolved_substeps(s)) {
  // The solver's pose (the body axes of the wall loads) is its first zone's.
  const std::string& first = run.mesh().zones.front();
  if (first.starts_with("rotor_") || first.starts_with("tilt_"))
    throw MeshError("resolved rotors: the mesh's first volume group is \"" + first +
                    "\"; it must be the body's zone (the one that does not turn)");
  std::vector<InterfaceAxis> axes;
  for (const RotorTurn& r : turns_) {
    axes.push_back({r.name, r.hub, r.axis});
    if (r.tilt) axes.push_back({"tilt_" + r.name, r.tilt->pivot, r.tilt->axis});
  }
  FlowSolver& solver = run.solver();
  solver.set_interfaces(axes, s.solver.resolved.conservative);
  solver.set_zone_poses(spinning_.poses(body));
  const Mesh& mesh = run.mesh();
  patch_rotor_.assign(mesh.patches.size(), -1);
  for (std::size_t k = 0; k < mesh.patches.size(); ++k)
    for (std::size_t i = 0; i < rotors_.size(); ++i)
      if (mesh.patches[k].kind == BoundaryKind::wall && is_rotor_wall(mesh.patches[k].name, rotors_[i].name))
        patch_rotor_[k] = static_cast<int>(i);
  for (std::size_t i = 0; i < rotors_.size(); ++i)
    if (std::find(patch_rotor_.begin(), patch_rotor_.end(), static_cast<int>(i)) == patch_rotor_.end())
      throw MeshError("resolved rotor \"" + rotors_[i].name + "\": no wall patch wall_" + rotors_[i].name + " or wall_" +
                      rotors_[i].name + "_* in the mesh (its blades)");
  mean_.resize(mesh.patches.size());
}

void ResolvedFlight::place_nacelles(std::span<const double> tilt, const RigidPose& body) {
  spinning_.set_tilt(tilt);
  run_.solver().set_zone_poses(spinning_.poses(body));
}

InnerStats ResolvedFlight::advance(double dt, const RigidPose& from, const RigidPose& to, double t,
                                   std::span<const double> omega, std::span<const double> tilt,
                                   const std::function<void(int, int)>& progress) {
  const double h = dt / substeps_, w = 1.0 / substeps_;
  std::fill(mean_.begin(), mean_.end(), PatchForce{});
  std::vector<double> tilt_from(spinning_.size()), tilt_now(spinning_.size());
  for (std::size_t i = 0; i < tilt_from.size(); ++i) tilt_from[i] = spinning_.tilt(i);
  InnerStats total;
  for (int k = 1; k <= substeps_; ++k) {
    spinning_.turn(omega, h);
    // The nacelles move at a constant rate over the step, to the commanded tilt at its end.
    for (std::size_t i = 0; i < tilt_now.size() && i < tilt.size(); ++i)
      tilt_now[i] = tilt_from[i] + (tilt[i] - tilt_from[i]) * k / substeps_;
    spinning_.set_tilt(tilt_now);
    const RigidPose body = interpolated(from, to, static_cast<double>(k) / substeps_);
    const InnerStats st = run_.advance_zones(h, spinning_.poses(body), t + k * h);
    total.iterations += st.iterations;
    total.first_order_faces += st.first_order_faces;
    if (k == 1) total.residual_first = st.residual_first;
    total.residual_last = st.residual_last;
    const std::span<const PatchForce> f = run_.solver().wall_forces(body.translation);
    for (std::size_t p = 0; p < mean_.size(); ++p) {
      mean_[p].force_inertial += w * f[p].force_inertial, mean_[p].moment_inertial += w * f[p].moment_inertial;
      mean_[p].force_body += w * f[p].force_body, mean_[p].moment_body += w * f[p].moment_body;
    }
    if (progress) progress(k, substeps_);
  }
  have_mean_ = true;
  return total;
}

std::span<const PatchForce> ResolvedFlight::patch_forces() {
  if (have_mean_) return mean_;
  const std::span<const PatchForce> f = run_.solver().wall_forces(run_.solver().pose().translation);
  std::copy(f.begin(), f.end(), mean_.begin());
  return mean_;
}

std::vector<RotorLoad> ResolvedFlight::rotor_loads() const {
  // Thrust along each rotor's axis as its nacelle holds it now.
  std::vector<ResolvedRotor> now(rotors_);
  for (std::size_t i = 0; i < now.size(); ++i) std::tie(now[i].hub, now[i].axis) = spinning_.hub_and_axis(i);
  return resolved_rotor_loads(run_.mesh(), mean_, now);
}

}  // namespace flightsim::solver
