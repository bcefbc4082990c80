// SPDX-License-Identifier: MIT
// Actuator disk on a partition: the same loads and sources at 1, 2 and 3 ranks, sources that
// carry exactly the loads' reaction, and the scaling laws of a disk in still air (issue 5);
// a disk in a tilting nacelle turns with it about its tilt line (issue 4).
#include "parallel/distribute.hpp"
#include "rotor/actuator_disk.hpp"
#include "rotor/polar_file.hpp"
#include "support/mpi_test_mesh.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace fs = flightsim::solver;
namespace ft = flightsim::solver::testing;

namespace {

constexpr double deg = std::numbers::pi / 180.0;

const fs::Mesh& global_mesh() {
  static const fs::Mesh m = ft::shared_test_mesh("disk_box", [](const std::filesystem::path& p) {
    ft::write_kuhn_tetra_box(p, 2.0, 1.0, 2.0, 14, 7, 14, 0.2, "farfield");
  });
  return m;
}

const fs::AirfoilPolar& polar() {
  static const fs::AirfoilPolar p = fs::read_polar_csv(FLIGHTSIM_SOURCE_DIR "/configs/airfoils/naca0012.csv");
  return p;
}

fs::DiskRotor rotor() {
  return {.name = "R1", .hub = {1.0, 0.5, 1.0}, .axis = {0.1, 1.0, -0.2}, .spin = -1, .radius = 0.7,
          .root_cutout = 0.15, .root_chord = 0.08, .tip_chord = 0.05, .twist = -8 * deg, .blades = 3,
          .polar = &polar()};
}

// A swirling, sheared flow, so that every station sees different air.
fs::Field5 flow(const fs::Mesh& m, double scale) {
  fs::Field5 q(m.n_cells());
  for (fs::CellIdx i = 0; i < m.n_cells(); ++i) {
    const double x = m.cells.cx[i] - 1.0, y = m.cells.cy[i] - 0.5, z = m.cells.cz[i] - 1.0;
    const fs::Primitive w{1.0 + 0.05 * x, scale * (0.02 - 0.05 * z), scale * (-0.06 + 0.03 * x * x), scale * 0.05 * x,
                          1.0 / 1.4 + 0.01 * y};
    fs::scatter(q, i, fs::to_conserved(w, fs::GasParams{}));
  }
  return q;
}

// The same rotor in a nacelle pivoting 0.15 below its hub about -z (positive tilt leans the
// thrust forwards).
fs::DiskRotor tilting_rotor() {
  fs::DiskRotor r = rotor();
  r.tilt = fs::TiltLine{{1.0, 0.35, 1.0}, {0.0, 0.0, -2.0}};
  return r;
}

// v turned right-handed about the unit vector k by angle t (Rodrigues), independent of the solver's poses.
flightsim::Vec3 rodrigues(const flightsim::Vec3& v, const flightsim::Vec3& k, double t) {
  return std::cos(t) * v + std::sin(t) * flightsim::cross(k, v) + (1.0 - std::cos(t)) * flightsim::dot(k, v) * k;
}

// Air at rest with uniform density and pressure: every station's section load is the same.
fs::Field5 uniform_still(const fs::Mesh& m) {
  fs::Field5 q(m.n_cells());
  for (fs::CellIdx i = 0; i < m.n_cells(); ++i) fs::scatter(q, i, fs::to_conserved({1.0, 0.0, 0.0, 0.0, 1.0 / 1.4}, {}));
  return q;
}

const fs::BodyMotion motion{.pose = {{0.3, -0.2, 0.1}, fs::axis_angle({0.3, 1.0, 0.2}, 0.4)},
                            .velocity_inertial = {0.05, -0.01, 0.02},
                            .rates_body = {0.01, 0.02, -0.03}};
const fs::DiskCommand command{.omega = 0.6, .collective = 9 * deg, .cyclic_lateral = 2 * deg, .cyclic_longitudinal = -1 * deg};

using ft::world_rank;

}  // namespace

TEST(ActuatorDisk, SourcesCarryTheReactionOfTheLoads) {
  const fs::Mesh& m = global_mesh();
  fs::ActuatorDisk disk(rotor(), {}, m, nullptr);
  std::vector<fs::CellSource> src;
  const fs::Field5 q = flow(m, 1.0);
  const fs::RotorLoad load = disk.evaluate(command, q, fs::GasParams{}, motion, src);
  ASSERT_GT(disk.global_cells(), 50u);
  flightsim::Vec3 sum{};
  double energy = 0.0, power = 0.0;
  for (const fs::CellSource& s : src) {
    sum += s.momentum;
    energy += s.energy;
    const fs::Primitive w = fs::to_primitive(fs::gather_conserved(q, s.cell), fs::GasParams{});
    power += flightsim::dot(s.momentum, flightsim::Vec3{w.u, w.v, w.w});
  }
  const flightsim::Vec3 reaction = -1.0 * fs::apply(fs::rotation_of(motion.pose.attitude), load.force_body);
  EXPECT_LE(flightsim::norm(sum - reaction), 1e-14 * flightsim::norm(reaction));
  EXPECT_NEAR(energy, power, 1e-15);
  EXPECT_GT(load.thrust, 0.0);
  EXPECT_NEAR(load.thrust, flightsim::dot(load.force_body, (1.0 / flightsim::norm(rotor().axis)) * rotor().axis), 1e-14);
  EXPECT_GT(load.torque, 0.0);
  std::printf("%d x %d stations, %d borrowed, slab %.4f, %zu cells, thrust %.5f torque %.6f\n", disk.radial_stations(),
              disk.azimuthal_stations(), disk.borrowed_stations(), disk.thickness(), disk.global_cells(), load.thrust,
              load.torque);
}

TEST(ActuatorDisk, InStillAirThrustGoesWithRpmSquaredAndVanishesStoppedOrAtRest) {
  const fs::Mesh& m = global_mesh();
  fs::ActuatorDisk disk(rotor(), {}, m, nullptr);
  std::vector<fs::CellSource> src;
  const fs::Field5 still = flow(m, 0.0);
  fs::DiskCommand c = command;
  const double t1 = disk.evaluate(c, still, {}, {}, src).thrust;
  c.omega *= 2.0;
  const double t2 = disk.evaluate(c, still, {}, {}, src).thrust;
  EXPECT_NEAR(t2 / t1, 4.0, 1e-12);
  c.omega = -c.omega;  // reversed
  EXPECT_LT(disk.evaluate(c, still, {}, {}, src).thrust, 0.0);
  c.omega = 0.0;
  EXPECT_EQ(disk.evaluate(c, still, {}, {}, src).thrust, 0.0);
  c = command, c.stopped = true;
  EXPECT_EQ(disk.evaluate(c, still, {}, {}, src).thrust, 0.0);
}

TEST(ActuatorDisk, ATiltedNacelleTurnsTheDiskItsCellsAndItsThrustAboutTheTiltLine) {
  const fs::Mesh& m = global_mesh();
  const fs::DiskRotor r = tilting_rotor();
  fs::ActuatorDisk disk(r, {}, m, nullptr);
  std::vector<fs::CellSource> src;
  const fs::Field5 still = uniform_still(m);
  fs::DiskCommand c = command;
  c.cyclic_lateral = c.cyclic_longitudinal = 0.0;  // collective alone: no in-plane force
  const double t0 = disk.evaluate(c, still, {}, {}, src).thrust;
  const std::size_t cells0 = disk.global_cells();
  c.tilt = 30 * deg;
  src.clear();
  const fs::RotorLoad load = disk.evaluate(c, still, {}, {}, src);
  const std::size_t cells30 = disk.global_cells();
  // Hub and axis turned about the line (pivot, -z) by 30 degrees.
  const flightsim::Vec3 k{0.0, 0.0, -1.0}, pivot = r.tilt->pivot, a0 = (1.0 / flightsim::norm(r.axis)) * r.axis;
  const flightsim::Vec3 hub = pivot + rodrigues(r.hub - pivot, k, c.tilt), axis = rodrigues(a0, k, c.tilt);
  EXPECT_LE(flightsim::norm(disk.hub() - hub), 1e-15);
  EXPECT_LE(flightsim::norm(disk.axis() - axis), 1e-15);
  EXPECT_GT(axis.x, a0.x + 0.4);  // leans forwards
  EXPECT_EQ(disk.tilt(), c.tilt);
  // Uniform still air: the same thrust wherever the disk is, along the tilted axis.
  EXPECT_NEAR(load.thrust, t0, 1e-13 * t0);
  EXPECT_LE(flightsim::norm(load.force_body - load.thrust * axis), 1e-12 * load.thrust);
  // The sources sit in the tilted slab, and are not the untilted disk's cells.
  ASSERT_GT(disk.global_cells(), 50u);
  std::size_t moved = 0;
  for (const fs::CellSource& s : src) {
    const flightsim::Vec3 d = flightsim::Vec3{m.cells.cx[s.cell], m.cells.cy[s.cell], m.cells.cz[s.cell]} - hub;
    const double along = flightsim::dot(d, axis), across = flightsim::norm(d - along * axis);
    EXPECT_LE(std::abs(along), 0.5 * disk.thickness() + 1e-14);
    EXPECT_GE(across, r.root_cutout * r.radius - 1e-14);
    EXPECT_LT(across, r.radius);
    const flightsim::Vec3 d0 = flightsim::Vec3{m.cells.cx[s.cell], m.cells.cy[s.cell], m.cells.cz[s.cell]} - r.hub;
    if (std::abs(flightsim::dot(d0, a0)) > 0.5 * disk.thickness()) ++moved;
  }
  EXPECT_GT(moved, src.size() / 4) << "of " << src.size();
  // Back at zero tilt: bit for bit the disk as built, in a swirling flow and a moving body.
  fs::ActuatorDisk fresh(r, {}, m, nullptr);
  std::vector<fs::CellSource> a_src, b_src;
  c = command;
  const fs::Field5 q = flow(m, 1.0);
  const fs::RotorLoad back = disk.evaluate(c, q, {}, motion, a_src), built = fresh.evaluate(c, q, {}, motion, b_src);
  EXPECT_EQ(disk.global_cells(), cells0);
  EXPECT_EQ(back.thrust, built.thrust);
  EXPECT_EQ(back.torque, built.torque);
  EXPECT_EQ(flightsim::norm(back.force_body - built.force_body), 0.0);
  ASSERT_EQ(a_src.size(), b_src.size());
  for (std::size_t i = 0; i < a_src.size(); ++i) {
    EXPECT_EQ(a_src[i].cell, b_src[i].cell);
    EXPECT_EQ(flightsim::norm(a_src[i].momentum - b_src[i].momentum), 0.0);
  }
  std::printf("tilted 30 deg: %zu cells (%zu at zero tilt, %zu outside its slab), thrust %.6f\n", cells30, cells0,
              moved, load.thrust);
}

// A gimballed hub (the V-22's proprotors): the tip-path plane leans by the cyclic a quarter turn
// behind the pitch, beta(psi) = -theta_1s cos psi + theta_1c sin psi, the thrust leans with it
// and the hub passes on no moment but the torque. Rigid blades under the same cyclic keep
// the thrust on the shaft and pass on a hub moment.
TEST(ActuatorDisk, AGimballedHubLeansItsThrustWithTheCyclicAndPassesOnOnlyTheTorque) {
  const fs::Mesh& m = global_mesh();
  fs::DiskRotor r = rotor();
  r.gimballed = true;
  fs::ActuatorDisk gimballed(r, {}, m, nullptr), rigid(rotor(), {}, m, nullptr);
  std::vector<fs::CellSource> src;
  const fs::Field5 still = uniform_still(m);
  fs::DiskCommand plain = command;
  plain.cyclic_lateral = plain.cyclic_longitudinal = 0.0;
  const fs::RotorLoad level = gimballed.evaluate(plain, still, {}, {}, src);
  const fs::RotorLoad leaned = gimballed.evaluate(command, still, {}, {}, src);
  // The expected plane: psi 0 aft (-x projected on the disk), e2 = axis x e1, the tip raised
  // by g . e_r with g = -theta_1s e1 + spin theta_1c e2.
  const flightsim::Vec3 a = (1.0 / flightsim::norm(r.axis)) * r.axis, aft{-1.0, 0.0, 0.0};
  const flightsim::Vec3 e1 = (1.0 / flightsim::norm(aft - flightsim::dot(aft, a) * a)) * (aft - flightsim::dot(aft, a) * a), e2 = flightsim::cross(a, e1);
  const flightsim::Vec3 g = -command.cyclic_longitudinal * e1 + r.spin * command.cyclic_lateral * e2;
  const flightsim::Vec3 tpp = rodrigues(a, (1.0 / flightsim::norm(flightsim::cross(g, a))) * flightsim::cross(g, a), flightsim::norm(g));
  EXPECT_NEAR(flightsim::dot(tpp, a), std::cos(flightsim::norm(g)), 1e-15);
  EXPECT_LT(flightsim::dot(tpp, g), 0.0);  // away from the raised tips
  // Still, uniform air: the same thrust as without cyclic, along the tip-path plane's normal.
  EXPECT_NEAR(leaned.thrust, level.thrust, 1e-13 * level.thrust);
  EXPECT_LE(flightsim::norm(leaned.force_body - leaned.thrust * tpp), 1e-12 * leaned.thrust);
  // About the hub only the torque, along the plane's normal.
  const flightsim::Vec3 hub_moment = leaned.moment_body - flightsim::cross(r.hub, leaned.force_body);
  EXPECT_LE(flightsim::norm(hub_moment - flightsim::dot(hub_moment, tpp) * tpp), 1e-13 * leaned.thrust * r.radius);
  EXPECT_NEAR(-flightsim::dot(hub_moment, tpp) * r.spin, leaned.torque, 1e-12 * leaned.torque);
  // Rigid blades: the thrust stays on the shaft, the uneven lift is a hub moment across it.
  const fs::RotorLoad stiff = rigid.evaluate(command, still, {}, {}, src);
  const flightsim::Vec3 stiff_moment = stiff.moment_body - flightsim::cross(r.hub, stiff.force_body);
  EXPECT_LT(flightsim::norm(stiff.force_body - flightsim::dot(stiff.force_body, a) * a), 0.2 * flightsim::norm(leaned.force_body - leaned.thrust * a));
  EXPECT_GT(flightsim::norm(stiff_moment - flightsim::dot(stiff_moment, a) * a), 0.01 * stiff.thrust * r.radius);
  // A shaft along +y and theta_1s > 0 alone: the thrust leans aft, by theta_1s.
  fs::DiskRotor upright = r;
  upright.axis = {0.0, 1.0, 0.0};
  fs::ActuatorDisk up(upright, {}, m, nullptr);
  fs::DiskCommand aft_cyclic = plain;
  aft_cyclic.cyclic_longitudinal = 3 * deg;
  const fs::RotorLoad back = up.evaluate(aft_cyclic, still, {}, {}, src);
  EXPECT_NEAR(std::atan2(-back.force_body.x, back.force_body.y), 3 * deg, 1e-12);
  EXPECT_NEAR(back.force_body.z, 0.0, 1e-12 * back.thrust);
}

TEST(ActuatorDisk, ADiskWithoutATiltLineIgnoresTheCommandsTilt) {
  const fs::Mesh& m = global_mesh();
  fs::ActuatorDisk disk(rotor(), {}, m, nullptr);
  std::vector<fs::CellSource> a, b;
  const fs::Field5 q = flow(m, 1.0);
  fs::DiskCommand c = command;
  const double t0 = disk.evaluate(c, q, {}, motion, a).thrust;
  c.tilt = 0.5;
  EXPECT_EQ(disk.evaluate(c, q, {}, motion, b).thrust, t0);
  EXPECT_EQ(disk.tilt(), 0.0);
  EXPECT_EQ(a.size(), b.size());
}

namespace {
// A partition's sums of loads and sources against the serial disk's, for one rotor and command.
void expect_ranks_give_the_serial_disk(const fs::DiskRotor& r, const fs::DiskCommand& cmd) {
  const fs::Mesh& g = global_mesh();
  fs::RankMesh rm = fs::distribute_mesh(g, MPI_COMM_WORLD);
  fs::ActuatorDisk par(r, {}, rm.mesh, rm.exchange.get());
  std::vector<fs::CellSource> src;
  const fs::RotorLoad lp = par.evaluate(cmd, flow(rm.mesh, 1.0), {}, motion, src);
  std::vector<double> sums{lp.force_body.x, lp.force_body.y, lp.force_body.z, lp.moment_body.x, lp.moment_body.y,
                           lp.moment_body.z, static_cast<double>(src.size())};
  flightsim::Vec3 f_src{};
  for (const fs::CellSource& s : src) f_src += s.momentum;
  sums.insert(sums.end(), {f_src.x, f_src.y, f_src.z});
  rm.exchange->sum(sums);
  if (world_rank() != 0) return;
  fs::ActuatorDisk ser(r, {}, g, nullptr);
  std::vector<fs::CellSource> src1;
  const fs::RotorLoad l1 = ser.evaluate(cmd, flow(g, 1.0), {}, motion, src1);
  const double f = flightsim::norm(l1.force_body), mo = flightsim::norm(l1.moment_body);
  EXPECT_NEAR(sums[0], l1.force_body.x, 1e-12 * f);
  EXPECT_NEAR(sums[1], l1.force_body.y, 1e-12 * f);
  EXPECT_NEAR(sums[2], l1.force_body.z, 1e-12 * f);
  EXPECT_NEAR(sums[3], l1.moment_body.x, 1e-12 * mo);
  EXPECT_NEAR(sums[4], l1.moment_body.y, 1e-12 * mo);
  EXPECT_NEAR(sums[5], l1.moment_body.z, 1e-12 * mo);
  EXPECT_EQ(sums[6], static_cast<double>(src1.size()));
  EXPECT_NEAR(lp.thrust, l1.thrust, 1e-12 * std::abs(l1.thrust));  // whole-rotor figures on every rank
  EXPECT_NEAR(lp.torque, l1.torque, 1e-12 * std::abs(l1.torque));
  const flightsim::Vec3 reaction = -1.0 * fs::apply(fs::rotation_of(motion.pose.attitude), l1.force_body);
  EXPECT_LE(flightsim::norm(flightsim::Vec3{sums[7], sums[8], sums[9]} - reaction), 1e-12 * f);
}
}  // namespace

TEST(ActuatorDisk, RanksGiveTheSerialLoadsAndSources) { expect_ranks_give_the_serial_disk(rotor(), command); }

TEST(ActuatorDisk, RanksGiveTheSerialLoadsAndSourcesOfATiltedDisk) {
  fs::DiskCommand c = command;
  c.tilt = 25 * deg;
  expect_ranks_give_the_serial_disk(tilting_rotor(), c);
}
