// SPDX-License-Identifier: MIT
#include "rotor/actuator_disk.hpp"

#include "rotor/blade_element.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <span>
#include <stdexcept>

namespace flightsim::solver {

namespace {

constexpr double two_pi = 2.0 * std::numbers::pi;

Vec3 unit(const Vec3& v) { return (1.0 / norm(v)) * v; }

Vec3 transpose_apply(const Rotation& r, const Vec3& v) noexcept {
  return {r.r0.x * v.x + r.r1.x * v.y + r.r2.x * v.z, r.r0.y * v.x + r.r1.y * v.y + r.r2.y * v.z,
          r.r0.z * v.x + r.r1.z * v.y + r.r2.z * v.z};
}

void check(const DiskRotor& r) {
  const std::string who = "rotor '" + r.name + "': ";
  if (!(r.radius > 0.0)) throw std::invalid_argument(who + "radius must be > 0");
  if (r.blades < 1) throw std::invalid_argument(who + "needs at least one blade");
  if (!(r.root_cutout >= 0.0 && r.root_cutout < 1.0)) throw std::invalid_argument(who + "root cutout must be in [0, 1)");
  if (!(r.root_chord > 0.0 && r.tip_chord > 0.0)) throw std::invalid_argument(who + "chords must be > 0");
  if (r.polar == nullptr || r.polar->alpha_rad.size() < 2) throw std::invalid_argument(who + "no airfoil polar");
  if (!(norm(r.axis) > 0.0)) throw std::invalid_argument(who + "axis must not be zero");
  if (r.tilt && !(norm(r.tilt->axis) > 0.0)) throw std::invalid_argument(who + "tilt axis must not be zero");
}

}  // namespace

ActuatorDisk::ActuatorDisk(const DiskRotor& rotor, const DiskDiscretisation& d, const Mesh& mesh, Exchange* exchange)
    : rotor_(rotor), tip_loss_(d.tip_loss), mesh_(&mesh), exchange_(exchange) {
  check(rotor_);
  rotor_.axis = unit(rotor_.axis);
  rotor_.spin = rotor_.spin >= 0 ? 1 : -1;
  if (rotor_.tilt) rotor_.tilt->axis = unit(rotor_.tilt->axis);
  const Vec3& a = rotor_.axis;
  Vec3 aft{-1.0, 0.0, 0.0};
  if (std::abs(dot(aft, a)) > 0.9) aft = {0.0, -1.0, 0.0};  // axis along x (tiltrotor cruise): psi 0 down
  e1_0_ = unit(aft - dot(aft, a) * a);
  e2_0_ = cross(a, e1_0_);
  const double R = rotor_.radius, r_cut = rotor_.root_cutout * R;
  const CellIdx n = mesh.n_owned;
  const auto& c = mesh.cells;

  // Cell size near the disk at zero tilt: the edge of a regular tetrahedron of the mean cell
  // volume there. It sets the stations and the slab, which stay as they are when the disk tilts.
  double near[2] = {0.0, 0.0};
  for (CellIdx i = 0; i < n; ++i) {
    const Vec3 dx = Vec3{c.cx[i], c.cy[i], c.cz[i]} - rotor_.hub;
    const double ax = dot(dx, a);
    if (std::abs(ax) < 0.25 * R && norm(dx - ax * a) < R) near[0] += 1.0, near[1] += c.volume[i];
  }
  if (exchange_) exchange_->sum(near);
  if (near[0] == 0.0)
    throw std::runtime_error("rotor '" + rotor_.name + "': no cell within a quarter radius of its disk (is the hub inside the mesh?)");
  const double h = std::cbrt(6.0 * std::numbers::sqrt2 * near[1] / near[0]);
  thickness_ = d.thickness > 0.0 ? d.thickness : 1.2 * h;
  n_r_ = d.radial > 0 ? d.radial : std::clamp(static_cast<int>(std::lround((R - r_cut) / h)), 3, 24);
  n_psi_ = d.azimuthal > 0 ? d.azimuthal : std::clamp(static_cast<int>(std::lround(two_pi * 0.75 * R / h)), 8, 72);
  dr_ = (R - r_cut) / n_r_;
  dpsi_ = two_pi / n_psi_;
  const int n_st = n_r_ * n_psi_;
  sums_.assign(5 * static_cast<std::size_t>(n_st), 0.0);
  ring_sums_.assign(5 * static_cast<std::size_t>(n_r_), 0.0);
  station_force_body_.assign(n_st, Vec3{});
  ring_density_.assign(n_r_ + 1, Vec3{});  // the last: the whole disk
  // What place() needs, sized once, so that a converting nacelle allocates nothing a step.
  volume_.assign(2 * static_cast<std::size_t>(n_st) + 1, 0.0);
  ring_.assign(n_r_, 0.0);
  ring_local_.assign(n_r_, 0.0);
  set_.resize(n_st);
  set_volume_.resize(n_st);
  local_fraction_.resize(n_st);
  place(0.0);
  // A tilted slab leaves the refined disk zone for coarser cells, so it holds fewer cells.
  cells_.reserve(2 * cells_.size());
}

void ActuatorDisk::tilt_to(double tilt) {
  if (rotor_.tilt && tilt != tilt_) place(tilt);
}

void ActuatorDisk::place(double tilt) {
  tilt_ = tilt;
  hub_ = rotor_.hub, axis_ = rotor_.axis, e1_ = e1_0_, e2_ = e2_0_;
  if (rotor_.tilt) {  // the nacelle's turn, as motion/spinning_rotors.hpp turns a resolved rotor's zone
    const RigidPose nacelle = turned_about(RigidPose{}, rotor_.tilt->pivot, rotor_.tilt->axis, tilt);
    const Rotation rot = rotation_of(nacelle.attitude);
    hub_ = nacelle.translation + apply(rot, rotor_.hub);
    axis_ = apply(rot, rotor_.axis), e1_ = apply(rot, e1_0_), e2_ = apply(rot, e2_0_);
  }
  const double R = rotor_.radius, r_cut = rotor_.root_cutout * R;
  const CellIdx n = mesh_->n_owned;
  const auto& c = mesh_->cells;
  const int n_st = n_r_ * n_psi_;
  // volume_: per station (summed over ranks in place), the count, then this rank's per station.
  std::fill(volume_.begin(), volume_.end(), 0.0);
  const std::span<double> global(volume_.data(), n_st + 1);
  const double* local = volume_.data() + n_st + 1;
  cells_.clear();
  for (CellIdx i = 0; i < n; ++i) {
    const Vec3 dx = Vec3{c.cx[i], c.cy[i], c.cz[i]} - hub_;
    const double ax = dot(dx, axis_);
    const Vec3 in_plane = dx - ax * axis_;
    const double rad = norm(in_plane);
    if (std::abs(ax) > 0.5 * thickness_ || rad < r_cut || rad >= R) continue;
    double psi = std::atan2(rotor_.spin * dot(in_plane, e2_), dot(in_plane, e1_));
    if (psi < 0.0) psi += two_pi;
    const int k = std::min(n_r_ - 1, static_cast<int>((rad - r_cut) / dr_));
    const int j = std::min(n_psi_ - 1, static_cast<int>(psi / dpsi_));
    cells_.push_back({i, k * n_psi_ + j, c.volume[i]});
    global[k * n_psi_ + j] += c.volume[i];
  }
  std::copy(global.begin(), global.begin() + n_st, volume_.begin() + n_st + 1);
  global[n_st] = static_cast<double>(cells_.size());
  if (exchange_) exchange_->sum(global);
  global_cells_ = static_cast<std::size_t>(global[n_st]);
  if (global_cells_ == 0)
    throw std::runtime_error("rotor '" + rotor_.name + "': no cell centre in its disk slab (thickness " +
                             std::to_string(thickness_) + " L" +
                             (rotor_.tilt ? ", tilt " + std::to_string(tilt * 180.0 / std::numbers::pi) + " deg" : "") +
                             "): the mesh is too coarse there, or set solver.actuator_disk.thickness_m");
  // Rings and the whole disk, global and local, for stations without cells of their own.
  std::fill(ring_.begin(), ring_.end(), 0.0);
  std::fill(ring_local_.begin(), ring_local_.end(), 0.0);
  double disk = 0.0, disk_local = 0.0;
  for (int s = 0; s < n_st; ++s) {
    ring_[s / n_psi_] += global[s], ring_local_[s / n_psi_] += local[s];
    disk += global[s], disk_local += local[s];
  }
  borrowed_ = 0;
  for (int s = 0; s < n_st; ++s) {
    const int k = s / n_psi_;
    if (global[s] > 0.0) set_[s] = Set::own, set_volume_[s] = global[s], local_fraction_[s] = local[s] / global[s];
    else if (ring_[k] > 0.0) set_[s] = Set::ring, set_volume_[s] = ring_[k], local_fraction_[s] = ring_local_[k] / ring_[k];
    else set_[s] = Set::disk, set_volume_[s] = disk, local_fraction_[s] = disk_local / disk;
    if (set_[s] != Set::own) ++borrowed_;
  }
}

RotorLoad ActuatorDisk::evaluate(const DiskCommand& cmd, const Field5& q, const GasParams& gas,
                                 const BodyMotion& motion, std::vector<CellSource>& out) {
  tilt_to(cmd.tilt);
  sample(q, gas);
  if (exchange_) exchange_->sum(sums_);
  return loads(cmd, q, gas, motion, out);
}

void ActuatorDisk::sample(const Field5& q, const GasParams& gas) {
  // Volume sums of density and inertial velocity per station (this rank's cells).
  std::fill(sums_.begin(), sums_.end(), 0.0);
  for (const DiskCell& dc : cells_) {
    const Primitive w = to_primitive(gather_conserved(q, dc.cell), gas);
    double* s = &sums_[5 * static_cast<std::size_t>(dc.station)];
    s[0] += dc.volume, s[1] += dc.volume * w.rho, s[2] += dc.volume * w.u, s[3] += dc.volume * w.v,
        s[4] += dc.volume * w.w;
  }
}

RotorLoad ActuatorDisk::loads(const DiskCommand& cmd, const Field5& q, const GasParams& gas, const BodyMotion& motion,
                              std::vector<CellSource>& out) {
  const int n_st = n_r_ * n_psi_;
  std::fill(ring_sums_.begin(), ring_sums_.end(), 0.0);
  double disk_sums[5] = {0, 0, 0, 0, 0};
  for (int s = 0; s < n_st; ++s)
    for (int m = 0; m < 5; ++m) ring_sums_[5 * (s / n_psi_) + m] += sums_[5 * s + m], disk_sums[m] += sums_[5 * s + m];

  const Rotation rot = rotation_of(motion.pose.attitude);
  const DiskRotor& rt = rotor_;
  // The blades' plane: the shaft's, or a gimballed hub's tip-path plane turned from it by the
  // flap tilt g (the tip rises by g . e_r) about g x axis.
  Vec3 a = axis_, e1 = e1_, e2 = e2_;
  double cyclic_lateral = cmd.cyclic_lateral, cyclic_longitudinal = cmd.cyclic_longitudinal;
  if (rt.gimballed) {
    const Vec3 g = -cyclic_longitudinal * e1_ + rt.spin * cyclic_lateral * e2_;
    if (norm(g) > 0.0) {
      const Rotation flap = rotation_of(axis_angle(cross(g, axis_), norm(g)));
      a = apply(flap, axis_), e1 = apply(flap, e1_), e2 = apply(flap, e2_);
    }
    cyclic_lateral = cyclic_longitudinal = 0.0;
  }
  const double R = rt.radius, cut = rt.root_cutout;
  const double omega = cmd.stopped ? 0.0 : cmd.omega;
  RotorLoad load;
  double inflow_area = 0.0, area = 0.0;
  std::fill(ring_density_.begin(), ring_density_.end(), Vec3{});
  for (int s = 0; s < n_st; ++s) {
    const int k = s / n_psi_;
    const double r = cut * R + (k + 0.5) * dr_, psi = (s % n_psi_ + 0.5) * dpsi_;
    const Vec3 e_r = std::cos(psi) * e1 + rt.spin * std::sin(psi) * e2;
    const Vec3 e_m = -std::sin(psi) * e1 + rt.spin * std::cos(psi) * e2;  // forward motion
    const Vec3 x = hub_ + r * e_r;
    const double* m = set_[s] == Set::own ? &sums_[5 * s] : set_[s] == Set::ring ? &ring_sums_[5 * k] : disk_sums;
    const double rho = m[1] / m[0];
    const Vec3 u{m[2] / m[0], m[3] / m[0], m[4] / m[0]};
    const Vec3 grid = motion.velocity_inertial + apply(rot, cross(motion.rates_body, x));
    const Vec3 rel = transpose_apply(rot, u - grid);  // body axes
    const double u_t = omega * r - dot(rel, e_m), u_p = -dot(rel, a);
    const double theta = cmd.collective + rt.twist * (r / R - 0.75) / (1.0 - cut) + cyclic_lateral * std::cos(psi) +
                         cyclic_longitudinal * std::sin(psi);
    const double chord = rt.root_chord + (rt.tip_chord - rt.root_chord) * (r / R - cut) / (1.0 - cut);
    const SectionLoad sl = section_load(rho, u_t, u_p, theta, chord, *rt.polar);
    const double f_tip = tip_loss_ ? prandtl_tip_loss(rt.blades, r / R, sl.phi) : 1.0;
    const double scale = rt.blades * dpsi_ / two_pi * dr_ * f_tip;
    const Vec3 f = scale * (sl.axial * a + sl.tangential * e_m);  // on the blades
    station_force_body_[s] = f;
    load.force_body += local_fraction_[s] * f;
    // A gimbal carries the blades' force through the hub, and of their moment only the torque.
    const Vec3 about_hub = cross(r * e_r, f);
    load.moment_body += local_fraction_[s] * (cross(hub_, f) + (rt.gimballed ? dot(about_hub, a) * a : about_hub));
    load.thrust += dot(f, a);
    load.torque -= r * scale * sl.tangential;
    load.inplane_body += f - dot(f, a) * a;
    inflow_area += u_p * r, area += r;
    if (set_[s] == Set::ring) ring_density_[k] -= (1.0 / set_volume_[s]) * f;
    if (set_[s] == Set::disk) ring_density_[n_r_] -= (1.0 / set_volume_[s]) * f;
  }
  load.mean_inflow = inflow_area / area;

  for (const DiskCell& dc : cells_) {
    const int k = dc.station / n_psi_;
    Vec3 f = ring_density_[k] + ring_density_[n_r_];
    if (set_[dc.station] == Set::own) f -= (1.0 / set_volume_[dc.station]) * station_force_body_[dc.station];
    const Vec3 f_in = dc.volume * apply(rot, f);
    const Primitive w = to_primitive(gather_conserved(q, dc.cell), gas);
    out.push_back({dc.cell, f_in, dot(f_in, Vec3{w.u, w.v, w.w})});
  }
  return load;
}

}  // namespace flightsim::solver
