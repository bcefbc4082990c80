// SPDX-License-Identifier: MIT
// The rotor-force model the controller tests fly against: the solver fixture's load
// (tests/fixtures/fixture_load.hpp: T = A n|n| along each axis at its hub, reaction torque
// −spin B n|n|), extended by what the fixture ignores so that the tiltrotor law can be
// tested too: thrust ∝ collective / design collective, and the thrust axis tilted by the
// longitudinal cyclic as the actuator disk tilts a gimballed hub's tip-path plane
// (rotor/actuator_disk.hpp): θ1s > 0 leans it aft, about body z.
#pragma once

#include <cmath>
#include <vector>

#include <Eigen/Geometry>

#include "rotor_setpoint.hpp"
#include "scenario/scenario.hpp"

namespace flightsim::control::testing {

struct BodyLoad {
  Eigen::Vector3d force_body_n = Eigen::Vector3d::Zero();
  Eigen::Vector3d moment_body_nm = Eigen::Vector3d::Zero();
};

inline BodyLoad rotor_load(const scenario::Aircraft& a, const std::vector<RotorSetpoint>& cmd) {
  BodyLoad load;
  for (std::size_t i = 0; i < a.rotors.size() && i < cmd.size(); ++i) {
    const auto& r = a.rotors[i];
    const double n2 = cmd[i].rpm * std::abs(cmd[i].rpm);
    const double pitch_ratio = r.collective_rad != 0.0 ? cmd[i].collective_rad / r.collective_rad : 1.0;
    const Eigen::Vector3d axis0(r.axis[0], r.axis[1], r.axis[2]);
    // θ1s turns the axis from +y toward −x (aft): a rotation about body z by θ1s.
    const Eigen::Vector3d axis =
        Eigen::AngleAxisd(cmd[i].cyclic_longitudinal_rad, Eigen::Vector3d::UnitZ()) * axis0;
    const Eigen::Vector3d thrust = a.thrust_coefficient_n_per_rpm2 * n2 * pitch_ratio * axis;
    const Eigen::Vector3d reaction = -r.spin * a.torque_coefficient_nm_per_rpm2 * n2 * axis;
    load.force_body_n += thrust;
    load.moment_body_nm += Eigen::Vector3d(r.hub_m[0], r.hub_m[1], r.hub_m[2]).cross(thrust) + reaction;
  }
  return load;
}

}  // namespace flightsim::control::testing
