// SPDX-License-Identifier: MIT
#include "flight/rotor_models/resolved_rotors.hpp"

#include "assembly/sliding_interface.hpp"
#include "mesh_naming/naming.hpp"
#include "scenario/scenario.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>
#include <tuple>

namespace flightsim::solver {

namespace {

Vec3 unit(const Vec3& v) { return (1.0 / norm(v)) * v; }

std::vector<ResolvedRotor> resolved_rotors(std::span<const RotorTurn> turns) {
  std::vector<ResolvedRotor> out;
  for (const RotorTurn& r : turns) out.push_back({r.name, r.hub, r.axis, r.spin >= 0 ? 1 : -1});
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

ResolvedRotorSetup resolved_rotor_setup(const scenario::Scenario& s, const ReferenceScales& scales) {
  const double l = scales.length_to_nondim(1.0);
  ResolvedRotorSetup setup{.substeps = resolved_substeps(s), .conservative = s.solver.resolved.conservative,
                           .blade_pitch = s.solver.resolved.blade_pitch};
  for (const scenario::RotorSpec& r : s.aircraft.rotors) {
    setup.rotors.push_back({r.name, l * r.hub_m, unit(r.axis), r.spin >= 0 ? 1 : -1, 0.0});
    setup.rotors.back().pitch = BladePitch{r.blades, r.collective_rad};
    if (r.tilt) setup.rotors.back().tilt = TiltLine{l * r.tilt->pivot_m, unit(r.tilt->axis)};
    if (r.hub == scenario::HubType::gimballed) setup.gimballed.push_back(r.name);
  }
  return setup;
}

ResolvedRotors::ResolvedRotors(ResolvedRotorSetup setup, FlowRun& run, const RigidPose& body)
    : run_(run),
      setup_(std::move(setup)),
      rotors_(resolved_rotors(setup_.rotors)),
      spinning_(run.mesh(), setup_.rotors),
      omega_(setup_.rotors.size(), 0.0),
      tilt_(setup_.rotors.size(), 0.0),
      pitch_(setup_.rotors.size()) {
  // The solver's pose (the body axes of the wall loads) is its first zone's.
  const std::string& first = run.mesh().zones.front();
  if (mesh_naming::rotor_of_zone(first) || mesh_naming::tilting_rotor_of_zone(first) ||
      mesh_naming::pitched_blade_of_zone(first))
    throw MeshError("resolved rotors: the mesh's first volume group is \"" + first +
                    "\"; it must be the body's zone (the one that does not turn)");
  std::vector<InterfaceAxis> axes;
  for (std::size_t i = 0; i < setup_.rotors.size(); ++i) {
    const RotorTurn& r = setup_.rotors[i];
    axes.push_back({r.name, r.hub, r.axis});
    if (r.tilt) axes.push_back({mesh_naming::tilt_zone_name(r.name), r.tilt->pivot, r.tilt->axis});
    for (std::size_t k = 0; k < spinning_.pitching_blades(i); ++k)
      axes.push_back({mesh_naming::pitch_zone_name(r.name, static_cast<int>(k)), r.hub, spinning_.pitch_axis(i, k)});
    if (setup_.blade_pitch && spinning_.pitching_blades(i) == 0)
      throw MeshError("resolved rotor \"" + r.name + "\": solver.resolved.blade_pitch is on but the mesh has no pitch zone " +
                      mesh_naming::pitch_zone_name(r.name, 0) +
                      " (mesh_preset meshes them; for a mesh_file without them set blade_pitch: false)");
    pitch_[i].collective = r.pitch ? r.pitch->meshed_collective : 0.0;
  }
  FlowSolver& solver = run.solver();
  solver.set_interfaces(axes, setup_.conservative);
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

std::string ResolvedRotors::describe() const {
  std::size_t pitching = 0;
  for (std::size_t i = 0; i < spinning_.size(); ++i) pitching += spinning_.pitching_blades(i);
  return "resolved rotors: " + std::to_string(rotors_.size()) + " behind sliding interfaces (" +
         (setup_.conservative ? "conservative fluxes" : "eq. (4) ghost states") + "), " +
         (pitching == 0 ? std::string("blades at their meshed pitch, ")
                        : std::to_string(pitching) + " blades in pitch zones" +
                              (setup_.blade_pitch ? " following collective and cyclic, " : " at their meshed pitch, ")) +
         std::to_string(setup_.substeps) + " solver substeps per flight step" +
         (setup_.gimballed.empty() || !setup_.blade_pitch
              ? std::string()
              : "; gimballed hubs (" + fmt::format("{}", fmt::join(setup_.gimballed, ", ")) +
                    ") do not flap here: their cyclic pitches rigid blades, a hub moment where the actuator disk tilts the disk");
}

RotorModelLoads ResolvedRotors::loads(const BodyMotion& /*motion*/) {
  if (!have_mean_) {  // before the first step: those of the current state
    const std::span<const PatchForce> f = run_.solver().wall_forces(run_.solver().pose().translation);
    std::copy(f.begin(), f.end(), mean_.begin());
  }
  return {mean_, rotor_loads()};
}

void ResolvedRotors::command(std::span<const DiskCommand> commands, const BodyMotion& motion, bool first) {
  for (std::size_t i = 0; i < omega_.size() && i < commands.size(); ++i) {
    omega_[i] = commands[i].stopped ? 0.0 : commands[i].omega, tilt_[i] = commands[i].tilt;
    if (setup_.blade_pitch)
      pitch_[i] = {commands[i].collective, commands[i].cyclic_lateral, commands[i].cyclic_longitudinal};
  }
  // The pitch law holds over the step (each blade's pitch follows its azimuth every substep).
  spinning_.set_pitch(pitch_);
  if (first) {  // start where the first command holds the nacelles, without motion
    spinning_.set_tilt(tilt_);
    run_.solver().set_zone_poses(spinning_.poses(motion.pose));
  }
}

InnerStats ResolvedRotors::advance(double dt, const RigidPose& from, const RigidPose& to, double t_from,
                                   double /*t_to*/, const StepProgress& progress) {
  const int m = setup_.substeps;
  const double h = dt / m, w = 1.0 / m;
  std::fill(mean_.begin(), mean_.end(), PatchForce{});
  std::vector<double> tilt_from(spinning_.size()), tilt_now(spinning_.size());
  for (std::size_t i = 0; i < tilt_from.size(); ++i) tilt_from[i] = spinning_.tilt(i);
  InnerStats total;
  for (int k = 1; k <= m; ++k) {
    spinning_.turn(omega_, h);
    // The nacelles move at a constant rate over the step, to the commanded tilt at its end.
    for (std::size_t i = 0; i < tilt_now.size() && i < tilt_.size(); ++i)
      tilt_now[i] = tilt_from[i] + (tilt_[i] - tilt_from[i]) * k / m;
    spinning_.set_tilt(tilt_now);
    const RigidPose body = interpolated(from, to, static_cast<double>(k) / m);
    const InnerStats st = run_.advance_zones(h, spinning_.poses(body), t_from + k * h);
    total.iterations += st.iterations;
    total.first_order_faces += st.first_order_faces;
    if (k == 1) total.residual_first = st.residual_first;
    total.residual_last = st.residual_last;
    const std::span<const PatchForce> f = run_.solver().wall_forces(body.translation);
    for (std::size_t p = 0; p < mean_.size(); ++p) {
      mean_[p].force_inertial += w * f[p].force_inertial, mean_[p].moment_inertial += w * f[p].moment_inertial;
      mean_[p].force_body += w * f[p].force_body, mean_[p].moment_body += w * f[p].moment_body;
    }
    if (progress) progress(k, m);
  }
  have_mean_ = true;
  return total;
}

void ResolvedRotors::rotor_angles(std::span<double> angle, std::span<double> tilt) const {
  for (std::size_t i = 0; i < angle.size() && i < spinning_.size(); ++i)
    angle[i] = spinning_.angle(i), tilt[i] = spinning_.tilt(i);
}

// The zones' angles and tilts, the last command (whose pitch law the zones follow: command()
// sets it on them), and the walls' mean over the last step's substeps (the loads of the state it
// reached).
void ResolvedRotors::save_state(StateWriter& out) const {
  out.put(static_cast<double>(spinning_.size()));
  for (std::size_t i = 0; i < spinning_.size(); ++i) out.put(spinning_.angle(i)), out.put(spinning_.tilt(i));
  out.put(omega_), out.put(tilt_);
  for (const SpinningRotors::PitchCommand& p : pitch_) out.put(std::initializer_list<double>{p.collective, p.lateral, p.longitudinal});
  out.put(have_mean_ ? 1.0 : 0.0);
  out.put(static_cast<double>(mean_.size()));
  for (const PatchForce& f : mean_) out.put(f.force_inertial), out.put(f.moment_inertial), out.put(f.force_body), out.put(f.moment_body);
}

void ResolvedRotors::restore_state(StateReader& in) {
  const auto n = static_cast<std::size_t>(in.next());
  if (n != spinning_.size())
    throw CheckpointError("the checkpoint has " + std::to_string(n) + " resolved rotors; this flight has " +
                          std::to_string(spinning_.size()));
  std::vector<double> angle(n), tilt(n);
  for (std::size_t i = 0; i < n; ++i) angle[i] = in.next(), tilt[i] = in.next();
  spinning_.set_angles(angle), spinning_.set_tilt(tilt);
  in.take(omega_), in.take(tilt_);
  for (SpinningRotors::PitchCommand& p : pitch_) p.collective = in.next(), p.lateral = in.next(), p.longitudinal = in.next();
  spinning_.set_pitch(pitch_);
  have_mean_ = in.next() != 0.0;
  if (static_cast<std::size_t>(in.next()) != mean_.size())
    throw CheckpointError("the checkpoint's resolved rotors have another number of wall patches than this mesh");
  for (PatchForce& f : mean_) f = {in.vec3(), in.vec3(), in.vec3(), in.vec3()};
}

std::vector<RotorLoad> ResolvedRotors::rotor_loads() const {
  std::vector<ResolvedRotor> now(rotors_);
  for (std::size_t i = 0; i < now.size(); ++i) std::tie(now[i].hub, now[i].axis) = spinning_.hub_and_axis(i);
  return resolved_rotor_loads(run_.mesh(), mean_, now);
}

}  // namespace flightsim::solver
