// SPDX-License-Identifier: MIT
// The in-process rotor-force model is the solver fixture's load where the fixture is
// defined (nominal collective, no cyclic), so the controller tests fly what the demo flies.
#include <gtest/gtest.h>

#include "control_test_files.hpp"
#include "fixture/fixture_load.hpp"
#include "rotor_force_model.hpp"

namespace flightsim::control {
namespace {

TEST(ControlForceModel, EqualsTheFixtureLoadAtNominalCollectiveIncludingReverseRotation) {
  const scenario::Scenario s = testing::config("demo.yaml");
  const std::vector<double> rpm = {0.0, 2400.0, 1900.0, -1500.0, 1930.0, 3999.0, 10.0, 1234.5};
  std::vector<RotorSetpoint> cmd;
  for (std::size_t i = 0; i < rpm.size(); ++i) {
    RotorSetpoint sp;
    sp.rpm = rpm[i];
    sp.collective_rad = s.aircraft.rotors[i].collective_rad;
    cmd.push_back(sp);
  }
  const auto ours = testing::rotor_load(s.aircraft, cmd);
  const auto fixture = fixture::fixture_load(s, rpm);
  EXPECT_LT((ours.force_body_n - fixture.force_body_n).norm(), 1e-9 * fixture.force_body_n.norm());
  EXPECT_LT((ours.moment_body_nm - fixture.moment_body_nm).norm(), 1e-9 * fixture.moment_body_nm.norm());
}

}  // namespace
}  // namespace flightsim::control
