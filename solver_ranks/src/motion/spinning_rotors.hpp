// SPDX-License-Identifier: MIT
#pragma once
// Resolved rotors in a flight (DESIGN §4, zone tree body -> optional tilt -> rotor spin ->
// optional blade pitch): each rotor's angle integrates its signed rate, so a rotor can slow,
// stop and reverse; a tilting rotor's nacelle zone (tilt_<R>) is the body's pose turned by the
// tilt angle about its tilt line, and the rotor's zone is its parent's pose (nacelle or body)
// turned by the rotor's angle about its axis line; a pitching blade's zone (pitch_<R>_<k>) is
// the rotor zone's pose turned about the blade's pitch axis by its pitch change
//   theta(psi) - theta_meshed,  theta(psi) = collective + cyclic_lateral cos psi + cyclic_longitudinal sin psi,
// psi the blade's azimuth as the actuator disk measures it (0 aft, growing with the rotation;
// rotor/actuator_disk.hpp), so both rotor models read a command alike. (motion/rigid_pose.hpp
// turned_about; lines in the mesh's frame.) Zones of no rotor (the body's) take the body's pose.
#include "mesh/mesh.hpp"
#include "mesh/raw_mesh.hpp"
#include "mesh_naming/blade_axes.hpp"
#include "motion/turning_zones.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <span>
#include <string>
#include <utility>
#include <vector>

namespace flightsim::solver {

class SpinningRotors {
 public:
  // A blade's pitch law (rad): theta(psi) = collective + lateral cos psi + longitudinal sin psi.
  struct PitchCommand {
    double collective = 0.0, lateral = 0.0, longitudinal = 0.0;
  };

  // Every rotor must have its zone rotor_<R> (MeshError naming the rotor and the zones there are).
  // A rotor whose blades have pitch zones in the mesh (pitch_<R>_<k>) needs RotorTurn::pitch; its
  // blades hold their meshed pitch until set_pitch.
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
      if (has_zone(mesh, mesh_naming::pitch_zone_name(r.name, 0))) {
        if (!r.pitch)
          throw MeshError("resolved rotor \"" + r.name + "\": the mesh has pitch zones for its blades but the rotor's blade "
                          "count and meshed collective are not given");
        add_pitch_zones(mesh, r, rotor);
      }
      rotors_.push_back(rotor);
      pitch_.push_back({rotor.meshed_collective, 0.0, 0.0});
    }
    angle_.assign(rotors_.size(), 0.0);
    tilt_.assign(rotors_.size(), 0.0);
  }

  // Turns rotor i by omega[i] dt: omega in rad per solver time unit, positive turning the rotor
  // its own spin way (the rotor_cmd's signed rpm), 0 when stopped.
  void turn(std::span<const double> omega, double dt) noexcept {
    for (std::size_t i = 0; i < rotors_.size() && i < omega.size(); ++i) angle_[i] += omega[i] * dt;
  }

  // Sets the angles turned (a restart from a checkpoint).
  void set_angles(std::span<const double> angle) noexcept {
    for (std::size_t i = 0; i < rotors_.size() && i < angle.size(); ++i) angle_[i] = angle[i];
  }

  // Sets the nacelle tilts (rad, about each tilt line; ignored for rotors that do not tilt).
  void set_tilt(std::span<const double> tilt) noexcept {
    for (std::size_t i = 0; i < rotors_.size() && i < tilt.size(); ++i)
      if (rotors_[i].tilt) tilt_[i] = tilt[i];
  }

  // Sets the blades' pitch laws (ignored for rotors whose blades do not pitch).
  void set_pitch(std::span<const PitchCommand> pitch) noexcept {
    for (std::size_t i = 0; i < rotors_.size() && i < pitch.size(); ++i) pitch_[i] = pitch[i];
  }

  // The zones' poses with the body at `body` (valid until the next call).
  std::span<const RigidPose> poses(const RigidPose& body) noexcept {
    for (RigidPose& p : poses_) p = body;
    for (std::size_t i = 0; i < rotors_.size(); ++i) {
      const Rotor& r = rotors_[i];
      RigidPose parent = body;
      if (r.tilt) parent = poses_[r.tilt_zone] = turned_about(body, r.tilt->pivot, r.tilt->axis, tilt_[i]);
      poses_[r.zone] = turned_about(parent, r.hub, r.axis, r.spin * angle_[i]);
      for (std::size_t k = 0; k < r.pitch_zones.size(); ++k)
        poses_[r.pitch_zones[k]] = turned_about(poses_[r.zone], r.hub, r.pitch_axes[k], r.spin * pitch_change(i, k));
    }
    return poses_;
  }

  // Blade k of rotor i: its azimuth psi now (rad, in [0, 2 pi)) and its pitch change from the
  // mesh's (rad; 0 for blades that do not pitch).
  [[nodiscard]] double blade_azimuth(std::size_t i, std::size_t k) const noexcept {
    const Rotor& r = rotors_[i];
    const Rotation turn = rotation_of(axis_angle(r.axis, r.spin * angle_[i]));
    const Vec3 e = apply(turn, r.pitch_axes[k]);
    const double psi = std::atan2(r.spin * dot(e, r.e2_aft), dot(e, r.e1_aft));
    return psi < 0.0 ? psi + 2.0 * std::numbers::pi : psi;
  }
  [[nodiscard]] double pitch_change(std::size_t i, std::size_t k) const noexcept {
    if (k >= rotors_[i].pitch_zones.size()) return 0.0;
    const double psi = blade_azimuth(i, k);
    const PitchCommand& c = pitch_[i];
    return c.collective + c.lateral * std::cos(psi) + c.longitudinal * std::sin(psi) - rotors_[i].meshed_collective;
  }
  [[nodiscard]] std::size_t pitching_blades(std::size_t i) const noexcept { return rotors_[i].pitch_zones.size(); }
  // Blade k of rotor i's pitch axis at rest (unit, mesh frame; through the hub).
  [[nodiscard]] const Vec3& pitch_axis(std::size_t i, std::size_t k) const noexcept { return rotors_[i].pitch_axes[k]; }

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
    std::vector<ZoneIdx> pitch_zones{};  // blade k's zone, empty: the blades do not pitch
    std::vector<Vec3> pitch_axes{};      // blade k's pitch axis at rest (unit, mesh frame)
    double meshed_collective = 0.0;
    Vec3 e1_aft{}, e2_aft{};             // psi = 0 and 90 deg at zero tilt (rotor/actuator_disk.cpp)
  };
  static bool has_zone(const Mesh& mesh, const std::string& name) {
    return std::find(mesh.zones.begin(), mesh.zones.end(), name) != mesh.zones.end();
  }
  static void add_pitch_zones(const Mesh& mesh, const RotorTurn& r, Rotor& rotor) {
    const Vec3 a = (1.0 / norm(r.axis)) * r.axis;
    for (int k = 0; k < r.pitch->blades; ++k) {
      const std::string name = mesh_naming::pitch_zone_name(r.name, k);
      const auto it = std::find(mesh.zones.begin(), mesh.zones.end(), name);
      if (it == mesh.zones.end())
        throw MeshError("resolved rotor \"" + r.name + "\": the mesh has pitch zones for " + std::to_string(k) + " of its " +
                        std::to_string(r.pitch->blades) + " blades (no zone " + name + ")");
      rotor.pitch_zones.push_back(static_cast<ZoneIdx>(it - mesh.zones.begin()));
      rotor.pitch_axes.push_back(mesh_naming::blade_pitch_axis(a, k, r.pitch->blades));
    }
    rotor.meshed_collective = r.pitch->meshed_collective;
    Vec3 aft{-1.0, 0.0, 0.0};
    if (std::abs(dot(aft, a)) > 0.9) aft = {0.0, -1.0, 0.0};
    rotor.e1_aft = (1.0 / norm(aft - dot(aft, a) * a)) * (aft - dot(aft, a) * a);
    rotor.e2_aft = cross(a, rotor.e1_aft);
  }
  static ZoneIdx tilt_zone_of(const Mesh& mesh, const std::string& rotor) {
    for (std::size_t k = 0; k < mesh.zones.size(); ++k)
      if (mesh.zones[k] == mesh_naming::tilt_zone_name(rotor)) return static_cast<ZoneIdx>(k);
    throw MeshError("tilting rotor \"" + rotor + "\": no zone tilt_" + rotor + " in the mesh (its nacelle)");
  }
  std::vector<RigidPose> poses_;  // one per mesh zone
  std::vector<Rotor> rotors_;
  std::vector<double> angle_, tilt_;
  std::vector<PitchCommand> pitch_;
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
