// SPDX-License-Identifier: MIT
#include "flight/rotor_models/actuator_disks.hpp"

#include "rotor/polar_file.hpp"
#include "scenario/scenario.hpp"

#include <spdlog/fmt/fmt.h>

#include <map>

namespace flightsim::solver {

ActuatorDiskSet make_actuator_disk_set(const scenario::Scenario& s, const ReferenceScales& scales,
                                       const FlowSolver& solver) {
  const scenario::Aircraft& ac = s.aircraft;
  const double l = scales.length_to_nondim(1.0);
  std::map<std::string, AirfoilPolar*> by_name;
  std::vector<std::unique_ptr<AirfoilPolar>> polars;
  std::vector<DiskRotor> rotors;
  for (const scenario::RotorSpec& r : ac.rotors) {
    if (!by_name.contains(r.airfoil)) {
      polars.push_back(std::make_unique<AirfoilPolar>(
          read_polar_csv(find_polar_file(r.airfoil, ac.source_file, {FLIGHTSIM_AIRFOIL_DIR}))));
      by_name[r.airfoil] = polars.back().get();
    }
    rotors.push_back({.name = r.name, .hub = l * r.hub_m, .axis = r.axis, .spin = r.spin,
                      .radius = l * r.radius_m, .root_cutout = r.root_cutout, .root_chord = l * r.root_chord_m,
                      .tip_chord = l * r.tip_chord_m, .twist = r.twist_rad, .blades = r.blades,
                      .gimballed = r.hub == scenario::HubType::gimballed, .polar = by_name[r.airfoil]});
    if (r.tilt) rotors.back().tilt = TiltLine{l * r.tilt->pivot_m, r.tilt->axis};
  }
  const scenario::ActuatorDiskConfig& d = s.solver.actuator_disk;
  return ActuatorDiskSet(rotors, std::move(polars),
                         {.radial = d.radial_stations, .azimuthal = d.azimuthal_stations,
                          .thickness = l * d.thickness_m, .tip_loss = d.tip_loss},
                         solver);
}

ActuatorDisks::ActuatorDisks(ActuatorDiskSet disks, FlowRun& run, const ReferenceScales& scales,
                             std::vector<DiskCommand> hover)
    : disks_(std::move(disks)), run_(run), scales_(scales), commands_(std::move(hover)), angle_(disks_.disks().size(), 0.0) {}

std::string ActuatorDisks::describe() const {
  std::string out;
  for (const ActuatorDisk& d : disks_.disks())
    out += fmt::format("{}actuator disk {}: {} x {} stations ({} borrow their ring's cells), slab {:.3f} m thick, {} cells",
                       out.empty() ? "" : "\n", d.rotor().name, d.radial_stations(), d.azimuthal_stations(),
                       d.borrowed_stations(), scales_.length_to_si(d.thickness()), d.global_cells());
  return out;
}

RotorModelLoads ActuatorDisks::loads(const BodyMotion& motion) {
  FlowSolver& solver = run_.solver();
  const std::span<const RotorLoad> rotors = disks_.evaluate(commands_, motion, solver, false);
  return {solver.wall_forces(motion.pose.translation), {rotors.begin(), rotors.end()}};
}

void ActuatorDisks::command(std::span<const DiskCommand> commands, const BodyMotion& motion, bool /*first*/) {
  commands_.assign(commands.begin(), commands.end());
  (void)disks_.evaluate(commands_, motion, run_.solver(), true);
}

InnerStats ActuatorDisks::advance(double dt, const RigidPose& /*from*/, const RigidPose& to, double /*t_from*/,
                                  double t_to, const StepProgress& /*progress*/) {
  for (std::size_t i = 0; i < angle_.size() && i < commands_.size(); ++i)
    if (!commands_[i].stopped) angle_[i] += commands_[i].omega * dt;
  return run_.advance(dt, to, t_to);
}

void ActuatorDisks::rotor_angles(std::span<double> angle, std::span<double> tilt) const {
  for (std::size_t i = 0; i < angle.size() && i < angle_.size(); ++i)
    angle[i] = angle_[i], tilt[i] = disks_.disks()[i].tilt();
}

// The angles turned and the last commands (the loads of the next state use them, 000 §2.3's
// weak coupling: the disks act with the command of the step before until the next arrives).
void ActuatorDisks::save_state(StateWriter& out) const {
  out.put(static_cast<double>(commands_.size()));
  for (const DiskCommand& c : commands_)
    out.put(std::initializer_list<double>{c.omega, c.collective, c.cyclic_lateral, c.cyclic_longitudinal, c.tilt,
                                          c.stopped ? 1.0 : 0.0});
  out.put(angle_);
}

void ActuatorDisks::restore_state(StateReader& in) {
  commands_.resize(static_cast<std::size_t>(in.next()));
  for (DiskCommand& c : commands_) {
    c.omega = in.next(), c.collective = in.next(), c.cyclic_lateral = in.next();
    c.cyclic_longitudinal = in.next(), c.tilt = in.next(), c.stopped = in.next() != 0.0;
  }
  in.take(angle_);
}

}  // namespace flightsim::solver
