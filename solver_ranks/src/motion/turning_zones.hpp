// SPDX-License-Identifier: MIT
#pragma once
// Rotor zones turning at constant rates about their axes in the body zone: the zone of each
// rotor (Mesh::zones "rotor_<R>") and the zones' poses at time t, each the body's pose composed
// with the rotor's turn (motion/rigid_pose.hpp turned_about).
#include "mesh/mesh.hpp"
#include "mesh_naming/naming.hpp"
#include "numerics/units.hpp"
#include "motion/rigid_pose.hpp"

#include <optional>
#include <span>
#include <string>
#include <vector>

namespace flightsim::solver {

// A nacelle's tilt line (body axes): the rotor's zone sits in the zone tilt_<R>, which turns
// about it (zone tree body -> tilt -> spin, DESIGN §4).
struct TiltLine {
  Vec3 pivot, axis;
};

// Blades that pitch (zone tree body -> tilt -> spin -> pitch): blade k of `blades` in the zone
// pitch_<R>_<k>, turning about its pitch axis (mesh_naming/blade_axes.hpp) through the hub.
struct BladePitch {
  int blades = 0;
  double meshed_collective = 0.0;  // rad: the blades' pitch at 0.75 R as meshed
};

struct RotorTurn {
  std::string name;  // R of the zone rotor_<R>
  Vec3 hub, axis;    // body axes, at zero tilt
  int spin = 1;      // +1: right-handed about the axis
  double rpm = 0.0;
  std::optional<TiltLine> tilt{};
  std::optional<BladePitch> pitch{};
};

struct TurningZone {
  ZoneIdx zone = 0;
  Vec3 hub, axis;
  double omega = 0.0;  // rad per solver time unit, signed by the spin
};

// Rotors without a zone of their name are left out (e.g. conformal disks).
[[nodiscard]] inline std::vector<TurningZone> turning_zones(const Mesh& mesh, std::span<const RotorTurn> rotors,
                                                             double time_unit_s) {
  std::vector<TurningZone> out;
  for (const RotorTurn& r : rotors)
    for (std::size_t k = 0; k < mesh.zones.size(); ++k)
      if (mesh.zones[k] == mesh_naming::rotor_zone_name(r.name))
        out.push_back({static_cast<ZoneIdx>(k), r.hub, r.axis, r.spin * rpm_to_rad_s(r.rpm) * time_unit_s});
  return out;
}

[[nodiscard]] inline std::vector<RigidPose> zone_poses_at(std::size_t n_zones, std::span<const TurningZone> zones, double t,
                                                          const RigidPose& body = {}) {
  std::vector<RigidPose> p(n_zones, body);
  for (const TurningZone& z : zones) p[z.zone] = turned_about(body, z.hub, z.axis, z.omega * t);
  return p;
}

}  // namespace flightsim::solver
