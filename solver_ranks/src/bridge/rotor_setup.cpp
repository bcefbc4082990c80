// SPDX-License-Identifier: MIT
#include "bridge/rotor_setup.hpp"

#include "rotor/polar_file.hpp"

#include <map>
#include <numbers>

namespace flightsim::solver {

namespace {
Vec3 vec(const scenario::Vec3& v, double scale = 1.0) { return {scale * v[0], scale * v[1], scale * v[2]}; }
Vec3 vec(const msg::Vec3& v, double scale) { return {scale * v.x(), scale * v.y(), scale * v.z()}; }
double rpm_to_omega(double rpm, const ReferenceScales& scales) {
  return scales.rate_to_nondim(rpm * 2.0 * std::numbers::pi / 60.0);
}
}  // namespace

ActuatorDiskSet make_actuator_disks(const scenario::Scenario& s, const ReferenceScales& scales, const FlowSolver& solver) {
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
    rotors.push_back({.name = r.name, .hub = vec(r.hub_m, l), .axis = vec(r.axis), .spin = r.spin,
                      .radius = l * r.radius_m, .root_cutout = r.root_cutout, .root_chord = l * r.root_chord_m,
                      .tip_chord = l * r.tip_chord_m, .twist = r.twist_rad, .blades = r.blades,
                      .polar = by_name[r.airfoil]});
    if (r.tilt) rotors.back().tilt = TiltLine{vec(r.tilt->pivot_m, l), vec(r.tilt->axis)};
  }
  const scenario::ActuatorDiskConfig& d = s.solver.actuator_disk;
  return ActuatorDiskSet(rotors, std::move(polars),
                         {.radial = d.radial_stations, .azimuthal = d.azimuthal_stations,
                          .thickness = l * d.thickness_m, .tip_loss = d.tip_loss},
                         solver);
}

void disk_commands(const msg::RotorCmd* cmd, const scenario::Aircraft& aircraft, const ReferenceScales& scales,
                   std::vector<DiskCommand>& out) {
  out.resize(aircraft.rotors.size());
  for (std::size_t i = 0; i < aircraft.rotors.size(); ++i) {
    const scenario::RotorSpec& r = aircraft.rotors[i];
    out[i] = {.omega = rpm_to_omega(r.hover_rpm, scales), .collective = r.collective_rad};
    if (!cmd) continue;
    for (const msg::RotorCommand& c : cmd->rotors())
      if (c.rotor() == r.name)
        out[i] = {.omega = rpm_to_omega(c.rpm(), scales), .collective = c.collective_rad(),
                  .cyclic_lateral = c.cyclic_lateral_rad(), .cyclic_longitudinal = c.cyclic_longitudinal_rad(),
                  .tilt = c.tilt_rad(), .stopped = c.stopped()};
  }
}

std::vector<RotorLoad> summed_over_ranks(std::span<const RotorLoad> loads, Exchange* exchange,
                                         bool scalars_per_rank) {
  std::vector<RotorLoad> out(loads.begin(), loads.end());
  if (!exchange) return out;
  constexpr std::size_t width = 11;
  std::vector<double> sums(width * out.size());
  for (std::size_t i = 0; i < out.size(); ++i) {
    const RotorLoad& l = out[i];
    const double row[width] = {l.force_body.x,   l.force_body.y,   l.force_body.z,   l.moment_body.x,
                               l.moment_body.y,  l.moment_body.z,  l.inplane_body.x, l.inplane_body.y,
                               l.inplane_body.z, l.thrust,         l.torque};
    std::copy(row, row + width, sums.begin() + static_cast<std::ptrdiff_t>(width * i));
  }
  exchange->sum(sums);
  for (std::size_t i = 0; i < out.size(); ++i) {
    const double* r = &sums[width * i];
    RotorLoad& l = out[i];
    l.force_body = {r[0], r[1], r[2]}, l.moment_body = {r[3], r[4], r[5]}, l.inplane_body = {r[6], r[7], r[8]};
    if (scalars_per_rank) l.thrust = r[9], l.torque = r[10];
  }
  return out;
}

BodyMotion body_motion(const msg::State& s, const RigidPose& pose, const ReferenceScales& scales) {
  return {.pose = pose, .velocity_inertial = vec(s.velocity_m_s(), scales.speed_to_nondim(1.0)),
          .rates_body = vec(s.body_rates_rad_s(), scales.rate_to_nondim(1.0))};
}

}  // namespace flightsim::solver
