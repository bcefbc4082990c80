// SPDX-License-Identifier: MIT
#pragma once
// Resolved rotors in a flight (DESIGN §4, zone tree body -> optional tilt -> rotor spin): each
// rotor's angle integrates its signed rate, so a rotor can slow, stop and reverse; a tilting
// rotor's nacelle zone (tilt_<R>) is the body's pose turned by the tilt angle about its tilt
// line, and the rotor's zone is its parent's pose (nacelle or body) turned by the rotor's
// angle about its axis line (motion/rigid_pose.hpp turned_about; lines in the mesh's frame).
// Zones of no rotor (the body's) take the body's pose.
#include "mesh/mesh.hpp"
#include "mesh/raw_mesh.hpp"
#include "motion/turning_zones.hpp"

#include <span>
#include <string>
#include <utility>
#include <vector>

namespace flightsim::solver {

class SpinningRotors {
 public:
  // Every rotor must have its zone rotor_<R> (MeshError naming the rotor and the zones there are).
  SpinningRotors(const Mesh& mesh, std::span<const RotorTurn> rotors) : poses_(mesh.zones.size()) {
    for (const RotorTurn& r : rotors) {
      const std::vector<TurningZone> z = turning_zones(mesh, std::span<const RotorTurn>(&r, 1), 1.0);
      if (z.empty()) {
        std::string zones;
        for (const std::string& name : mesh.zones) zones += (zones.empty() ? "" : ", ") + name;
        throw MeshError("resolved rotor \"" + r.name + "\": no zone rotor_" + r.name + " in the mesh (zones: " + zones + ")");
      }
      Rotor rotor{z.front().zone, r.hub, r.axis, r.spin >= 0 ? 1 : -1, r.tilt, 0};
      if (r.tilt) rotor.tilt_zone = tilt_zone_of(mesh, r.name);
      rotors_.push_back(rotor);
    }
    angle_.assign(rotors_.size(), 0.0);
    tilt_.assign(rotors_.size(), 0.0);
  }

  // Turns rotor i by omega[i] dt: omega in rad per solver time unit, positive turning the rotor
  // its own spin way (the rotor_cmd's signed rpm), 0 when stopped.
  void turn(std::span<const double> omega, double dt) noexcept {
    for (std::size_t i = 0; i < rotors_.size() && i < omega.size(); ++i) angle_[i] += omega[i] * dt;
  }

  // Sets the nacelle tilts (rad, about each tilt line; ignored for rotors that do not tilt).
  void set_tilt(std::span<const double> tilt) noexcept {
    for (std::size_t i = 0; i < rotors_.size() && i < tilt.size(); ++i)
      if (rotors_[i].tilt) tilt_[i] = tilt[i];
  }

  // The zones' poses with the body at `body` (valid until the next call).
  std::span<const RigidPose> poses(const RigidPose& body) noexcept {
    for (RigidPose& p : poses_) p = body;
    for (std::size_t i = 0; i < rotors_.size(); ++i) {
      const Rotor& r = rotors_[i];
      RigidPose parent = body;
      if (r.tilt) parent = poses_[r.tilt_zone] = turned_about(body, r.tilt->pivot, r.tilt->axis, tilt_[i]);
      poses_[r.zone] = turned_about(parent, r.hub, r.axis, r.spin * angle_[i]);
    }
    return poses_;
  }

  // Rotor i's hub and thrust axis in body axes at its current tilt.
  [[nodiscard]] std::pair<Vec3, Vec3> hub_and_axis(std::size_t i) const noexcept {
    const Rotor& r = rotors_[i];
    if (!r.tilt) return {r.hub, r.axis};
    const RigidPose nacelle = turned_about(RigidPose{}, r.tilt->pivot, r.tilt->axis, tilt_[i]);
    const Rotation rot = rotation_of(nacelle.attitude);
    return {nacelle.translation + apply(rot, r.hub), apply(rot, r.axis)};
  }

  // Rotor i's angle turned since the start, in its own spin sense (rad), and its tilt (rad).
  [[nodiscard]] double angle(std::size_t i) const noexcept { return angle_[i]; }
  [[nodiscard]] double tilt(std::size_t i) const noexcept { return tilt_[i]; }
  [[nodiscard]] std::size_t size() const noexcept { return rotors_.size(); }

 private:
  struct Rotor {
    ZoneIdx zone;
    Vec3 hub, axis;
    int spin;
    std::optional<TiltLine> tilt;
    ZoneIdx tilt_zone;
  };
  static ZoneIdx tilt_zone_of(const Mesh& mesh, const std::string& rotor) {
    for (std::size_t k = 0; k < mesh.zones.size(); ++k)
      if (mesh.zones[k] == mesh_naming::tilt_zone_name(rotor)) return static_cast<ZoneIdx>(k);
    throw MeshError("tilting rotor \"" + rotor + "\": no zone tilt_" + rotor + " in the mesh (its nacelle)");
  }
  std::vector<RigidPose> poses_;  // one per mesh zone
  std::vector<Rotor> rotors_;
  std::vector<double> angle_, tilt_;
};

// The pose a fraction s in [0, 1] of the way from a to b: translation linearly, attitude by
// normalised linear interpolation on the shorter arc (the substeps of one flight step turn the
// body by a small angle, where this is slerp to O(angle^3)).
inline RigidPose interpolated(const RigidPose& a, const RigidPose& b, double s) noexcept {
  const Quaternion& p = a.attitude;
  Quaternion q = b.attitude;
  if (p.w * q.w + p.x * q.x + p.y * q.y + p.z * q.z < 0.0) q = {-q.w, -q.x, -q.y, -q.z};
  Quaternion m{p.w + s * (q.w - p.w), p.x + s * (q.x - p.x), p.y + s * (q.y - p.y), p.z + s * (q.z - p.z)};
  const double n = std::sqrt(m.w * m.w + m.x * m.x + m.y * m.y + m.z * m.z);
  m = {m.w / n, m.x / n, m.y / n, m.z / n};
  return {a.translation + s * (b.translation - a.translation), m};
}

}  // namespace flightsim::solver
