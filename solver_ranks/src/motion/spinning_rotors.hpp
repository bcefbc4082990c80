// SPDX-License-Identifier: MIT
#pragma once
// Resolved rotors in a flight (DESIGN §4, zone tree body -> rotor spin): each rotor's angle
// integrates its signed rate, so a rotor can slow, stop and reverse; its zone's pose is the
// body's pose turned by that angle about the rotor's axis line (motion/rigid_pose.hpp
// turned_about). Zones of no rotor (the body's) take the body's pose.
#include "mesh/mesh.hpp"
#include "mesh/raw_mesh.hpp"
#include "motion/turning_zones.hpp"

#include <span>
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
      rotors_.push_back({z.front().zone, r.hub, r.axis, r.spin >= 0 ? 1 : -1});
    }
    angle_.assign(rotors_.size(), 0.0);
  }

  // Turns rotor i by omega[i] dt: omega in rad per solver time unit, positive turning the rotor
  // its own spin way (the rotor_cmd's signed rpm), 0 when stopped.
  void turn(std::span<const double> omega, double dt) noexcept {
    for (std::size_t i = 0; i < rotors_.size() && i < omega.size(); ++i) angle_[i] += omega[i] * dt;
  }

  // The zones' poses with the body at `body` (valid until the next call).
  std::span<const RigidPose> poses(const RigidPose& body) noexcept {
    for (RigidPose& p : poses_) p = body;
    for (std::size_t i = 0; i < rotors_.size(); ++i)
      poses_[rotors_[i].zone] = turned_about(body, rotors_[i].hub, rotors_[i].axis, rotors_[i].spin * angle_[i]);
    return poses_;
  }

  // Rotor i's angle turned since the start, in its own spin sense (rad).
  [[nodiscard]] double angle(std::size_t i) const noexcept { return angle_[i]; }
  [[nodiscard]] std::size_t size() const noexcept { return rotors_.size(); }

 private:
  struct Rotor {
    ZoneIdx zone;
    Vec3 hub, axis;
    int spin;
  };
  std::vector<RigidPose> poses_;  // one per mesh zone
  std::vector<Rotor> rotors_;
  std::vector<double> angle_;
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
