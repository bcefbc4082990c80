// SPDX-License-Identifier: MIT
// Resolved rotors' zones in a flight (motion/spinning_rotors.hpp): each rotor's angle integrates
// its signed rate (slowing, stopping, reversing), its zone's pose is the body's turned by that
// angle about the rotor's axis in its spin sense, and the body's pose between two flight
// states is interpolated for the substeps. On the two-zone case of two_zone_mesh.hpp.
#include "assembly/sliding_interface.hpp"
#include "mesh/mesh_builder.hpp"
#include "motion/spinning_rotors.hpp"
#include "two_zone_mesh.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace fs = flightsim::solver;

namespace {

const fs::Mesh& two_zones() {
  static const fs::Mesh mesh = fs::build_mesh(fs::testing::two_zone_raw_mesh());
  return mesh;
}

std::vector<fs::RotorTurn> rotors(int spin_b) {
  std::vector<fs::RotorTurn> out;
  const auto axes = fs::testing::two_zone_axes();
  out.push_back({axes[0].name, axes[0].hub, axes[0].axis, 1, 0.0});
  out.push_back({axes[1].name, axes[1].hub, axes[1].axis, spin_b, 0.0});
  return out;
}

fs::ZoneIdx zone_of(const fs::Mesh& mesh, const std::string& name) {
  for (std::size_t k = 0; k < mesh.zones.size(); ++k)
    if (mesh.zones[k] == name) return static_cast<fs::ZoneIdx>(k);
  ADD_FAILURE() << "no zone " << name;
  return 0;
}

void expect_same(const fs::RigidPose& a, const fs::RigidPose& b, double tol) {
  EXPECT_NEAR(a.translation.x, b.translation.x, tol);
  EXPECT_NEAR(a.translation.y, b.translation.y, tol);
  EXPECT_NEAR(a.translation.z, b.translation.z, tol);
  const double same = a.attitude.w * b.attitude.w + a.attitude.x * b.attitude.x + a.attitude.y * b.attitude.y +
                      a.attitude.z * b.attitude.z;
  EXPECT_NEAR(std::abs(same), 1.0, tol);
}

}  // namespace

TEST(SpinningRotors, AnglesIntegrateSignedRatesThroughStopAndReversal) {
  const fs::Mesh& mesh = two_zones();
  fs::SpinningRotors spinning(mesh, rotors(-1));
  const double w = 0.8, dt = 0.05;
  for (int k = 0; k < 3; ++k) spinning.turn(std::vector<double>{w, w}, dt);  // both forwards
  spinning.turn(std::vector<double>{0.0, w}, dt);                              // A stopped
  for (int k = 0; k < 2; ++k) spinning.turn(std::vector<double>{-2.0 * w, 0.5 * w}, dt);  // A reversed, B slower
  EXPECT_NEAR(spinning.angle(0), 3 * w * dt - 4 * w * dt, 1e-15);
  EXPECT_NEAR(spinning.angle(1), 4 * w * dt + w * dt, 1e-15);

  const fs::RigidPose body{{0.3, -1.0, 2.0}, fs::axis_angle({0.2, 1.0, -0.4}, 0.7)};
  const auto poses = spinning.poses(body);
  ASSERT_EQ(poses.size(), mesh.zones.size());
  const auto axes = fs::testing::two_zone_axes();
  expect_same(poses[zone_of(mesh, "body")], body, 1e-15);
  // A turns its own way (+1) and B the other (-1): the zones' turns relative to the body.
  const fs::RigidPose& a = poses[zone_of(mesh, "rotor_A")];
  const fs::RigidPose& b = poses[zone_of(mesh, "rotor_B")];
  expect_same(a, fs::turned_about(body, axes[0].hub, axes[0].axis, spinning.angle(0)), 1e-15);
  EXPECT_NEAR(fs::relative_turn(body, a, axes[0].axis), spinning.angle(0), 1e-14);
  EXPECT_NEAR(fs::relative_turn(body, b, axes[1].axis), -spinning.angle(1), 1e-14);
}

TEST(SpinningRotors, RotorWithoutItsZoneIsNamed) {
  std::vector<fs::RotorTurn> r = rotors(1);
  r[1].name = "FLU";
  try {
    fs::SpinningRotors spinning(two_zones(), r);
    FAIL() << "no error";
  } catch (const fs::MeshError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("resolved rotor \"FLU\": no zone rotor_FLU in the mesh"), std::string::npos) << what;
    EXPECT_NE(what.find("rotor_A"), std::string::npos) << what;
  }
}

TEST(SpinningRotors, BodyPoseBetweenTwoStatesForTheSubsteps) {
  const flightsim::Vec3 axis{0.3, 1.0, -0.2};
  const fs::RigidPose a{{1.0, 2.0, 3.0}, fs::axis_angle({1.0, 0.0, 0.5}, 0.4)};
  const double turn = 0.12;  // a flight step's rotation of the body, large for 20 ms
  fs::RigidPose b{{1.5, 1.0, 3.25}, fs::axis_angle(axis, turn) * a.attitude};
  expect_same(fs::interpolated(a, b, 0.0), a, 1e-15);
  expect_same(fs::interpolated(a, b, 1.0), b, 1e-15);
  b.attitude = {-b.attitude.w, -b.attitude.x, -b.attitude.y, -b.attitude.z};  // the same attitude
  for (const double s : {0.25, 0.5, 0.75}) {
    const fs::RigidPose m = fs::interpolated(a, b, s);
    EXPECT_NEAR(m.translation.x, 1.0 + 0.5 * s, 1e-15);
    EXPECT_NEAR(m.translation.y, 2.0 - s, 1e-15);
    const fs::Quaternion& q = m.attitude;
    EXPECT_NEAR(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z, 1.0, 1e-15);
    // On the arc from a to b about `axis`: a's attitude turned by s * turn, to O(turn^3).
    const fs::RigidPose slerp{m.translation, fs::axis_angle(axis, s * turn) * a.attitude};
    expect_same(m, slerp, s == 0.5 ? 1e-15 : 1e-6);
  }
}
