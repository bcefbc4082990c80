// SPDX-License-Identifier: MIT
// Every file in configs/ loads, and its key figures are what the reference studies say.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include <gtest/gtest.h>

#include "scenario_test_files.hpp"

namespace flightsim::scenario {
namespace {

using testing::configs_dir;

constexpr double g0 = 9.80665;

const RotorSpec& rotor(const Aircraft& a, std::string_view name) {
  const auto it = std::find_if(a.rotors.begin(), a.rotors.end(), [&](const RotorSpec& r) { return r.name == name; });
  if (it == a.rotors.end()) throw std::runtime_error("no rotor " + std::string(name));
  return *it;
}

TEST(ScenarioConfigs, EveryScenarioAndAircraftFileInConfigsLoads) {
  int scenarios = 0;
  int aircraft = 0;
  testing::TempDir dir;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(configs_dir)) {
    if (entry.path().extension() != ".yaml") continue;
    SCOPED_TRACE(entry.path().string());
    if (entry.path().parent_path().filename() == "aircraft") {
      // An aircraft file alone is not a scenario: load it through a minimal one.
      const auto file = dir.write("uses_" + entry.path().filename().string(),
                                  "name: t\naircraft: " + entry.path().string() + "\ntime: {dt_s: 0.01, steps: 1}\n");
      EXPECT_NO_THROW((void)load_scenario(file));
      ++aircraft;
    } else {
      EXPECT_NO_THROW((void)load_scenario(entry.path()));
      ++scenarios;
    }
  }
  EXPECT_GE(aircraft, 2);  // octorotor and tiltrotor
  EXPECT_GE(scenarios, 20);  // demo + 19 reference-study flights
}

TEST(ScenarioConfigs, DemoIsOctorotorSpinUpHoverThenFluStopOnActuatorDisks) {
  const Scenario s = load_scenario(configs_dir / "demo.yaml");
  EXPECT_EQ(s.name, "demo");
  EXPECT_EQ(s.aircraft.kind, AircraftKind::multicopter);
  EXPECT_EQ(s.aircraft.mass_kg, 400.0);
  EXPECT_EQ(s.aircraft.reference_length_m, 4.0);
  EXPECT_EQ(s.aircraft.size_m, (Vec3{4.0, 2.0, 4.0}));
  EXPECT_EQ(s.aircraft.rotors.size(), 8u);
  EXPECT_EQ(s.solver.model, SolverModel::euler);
  EXPECT_EQ(s.solver.rotor_model, RotorModel::actuator_disk);
  EXPECT_EQ(s.solver.euler.mesh_preset, "coarse");
  EXPECT_TRUE(s.solver.euler.mesh_file.empty());
  EXPECT_EQ(s.solver.ranks, 2);
  EXPECT_EQ(s.control.law, ControlLaw::octorotor_pd);
  EXPECT_EQ(s.control.octorotor_pd.allocation, Allocation::fixed);
  EXPECT_EQ(s.control.rpm_max, 4000.0);
  EXPECT_EQ(s.time.dt_s, 0.02);
  EXPECT_EQ(s.time.steps, 500);  // 10 s at 0.02 s
  EXPECT_EQ(s.initial.position_m, (Vec3{0.0, 0.5, 0.0}));
  // Captive spin-up and trim, release into the 001 §3.3 hover at 0.5 m, then FLU stops (§4.1).
  ASSERT_EQ(s.mission.phases.size(), 3u);
  EXPECT_EQ(s.mission.phases[0].kind, PhaseKind::captive_trim);
  EXPECT_EQ(s.mission.phases[0].spin_up_s, 1.0);
  EXPECT_EQ(s.mission.phases[0].until.kind, PhaseEnd::lift_balanced);
  EXPECT_EQ(s.mission.phases[1].kind, PhaseKind::hover);
  EXPECT_EQ(s.mission.phases[1].altitude_m, 0.5);
  EXPECT_EQ(s.mission.phases[2].stop_rotors, (std::vector<std::string>{"FLU"}));
  EXPECT_EQ(s.mission.phases[2].until.kind, PhaseEnd::never);
  EXPECT_EQ(s.output.field_every, 5);
  EXPECT_EQ(s.aircraft.source_file, (configs_dir / "aircraft" / "sd03_octorotor.yaml").lexically_normal());
}

TEST(ScenarioConfigs, OctorotorThrustCoefficientHoldsTheWeightAtHoverRpm) {
  const Aircraft a = load_scenario(configs_dir / "demo.yaml").aircraft;
  double thrust = 0.0;
  for (const RotorSpec& r : a.rotors) {
    EXPECT_EQ(r.hover_rpm, 1930.0);
    EXPECT_EQ(r.blades, 3);
    thrust += a.thrust_coefficient_n_per_rpm2 * r.hover_rpm * r.hover_rpm;
  }
  EXPECT_NEAR(thrust / (a.mass_kg * g0), 1.0, 1e-15);
}

TEST(ScenarioConfigs, OctorotorRotorsFormContraRotatingPairsWhoseTorquesCancel) {
  const Aircraft a = load_scenario(configs_dir / "demo.yaml").aircraft;
  const std::vector<std::string> names = {"FLU", "FLL", "FRU", "FRL", "RLU", "RLL", "RRU", "RRL"};
  ASSERT_EQ(a.rotors.size(), names.size());
  for (std::size_t i = 0; i < names.size(); ++i) EXPECT_EQ(a.rotors[i].name, names[i]);
  Vec3 yaw_torque_upper{}, yaw_torque_lower{};
  for (const RotorSpec& r : a.rotors) {
    SCOPED_TRACE(r.name);
    EXPECT_EQ(r.hub_m[0] > 0.0, r.name[0] == 'F');   // front: +x
    EXPECT_EQ(r.hub_m[2] < 0.0, r.name[1] == 'L');   // left: -z (z starboard)
    EXPECT_EQ(r.axis, (Vec3{0.0, 1.0, 0.0}));
    // Coaxial partner: same x, z; the upper one above; opposite spin.
    const RotorSpec& partner = rotor(a, r.name.substr(0, 2) + (r.name[2] == 'U' ? "L" : "U"));
    EXPECT_EQ(r.hub_m[0], partner.hub_m[0]);
    EXPECT_EQ(r.hub_m[2], partner.hub_m[2]);
    EXPECT_EQ(r.hub_m[1] > partner.hub_m[1], r.name[2] == 'U');
    EXPECT_EQ(r.spin, -partner.spin);
    Vec3& sum = r.name[2] == 'U' ? yaw_torque_upper : yaw_torque_lower;
    sum[1] += r.spin * a.torque_coefficient_nm_per_rpm2 * r.hover_rpm * r.hover_rpm;
  }
  // Diagonal pairs alike: FL with RR, FR with RL.
  EXPECT_EQ(rotor(a, "FLU").spin, rotor(a, "RRU").spin);
  EXPECT_EQ(rotor(a, "FRU").spin, rotor(a, "RLU").spin);
  EXPECT_NE(rotor(a, "FLU").spin, rotor(a, "FRU").spin);
  EXPECT_EQ(yaw_torque_upper[1], 0.0);
  EXPECT_EQ(yaw_torque_lower[1], 0.0);
  // Tips inside the stated 4 m x 4 m extent.
  for (const RotorSpec& r : a.rotors) {
    EXPECT_LE(std::abs(r.hub_m[0]) + r.radius_m, a.size_m[0] / 2 + 1e-12);
    EXPECT_LE(std::abs(r.hub_m[2]) + r.radius_m, a.size_m[2] / 2 + 1e-12);
  }
}

TEST(ScenarioConfigs, OctorotorInertiaIsTheStatedDiagonalEstimate) {
  const Aircraft a = load_scenario(configs_dir / "demo.yaml").aircraft;
  EXPECT_EQ(a.inertia_kg_m2, (Mat3{206.0, 0.0, 0.0, 0.0, 307.0, 0.0, 0.0, 0.0, 292.0}));
  EXPECT_NEAR(rotor(a, "FLU").twist_rad, -10.0 * std::numbers::pi / 180.0, 1e-16);
  EXPECT_NEAR(rotor(a, "FLU").collective_rad, 10.3 * std::numbers::pi / 180.0, 1e-16);
}

TEST(ScenarioConfigs, TiltrotorIsV22Like) {
  const Scenario s = load_scenario(configs_dir / "studies" / "000_descent_002.yaml");
  const Aircraft& a = s.aircraft;
  EXPECT_EQ(a.kind, AircraftKind::tiltrotor);
  EXPECT_EQ(a.mass_kg, 21545.0);
  EXPECT_EQ(a.reference_length_m, 17.48);
  ASSERT_EQ(a.rotors.size(), 2u);
  double thrust = 0.0;
  for (const RotorSpec& r : a.rotors) {
    EXPECT_EQ(r.radius_m, 5.8);
    EXPECT_EQ(r.blades, 3);
    EXPECT_EQ(r.hover_rpm, 397.0);
    thrust += a.thrust_coefficient_n_per_rpm2 * r.hover_rpm * r.hover_rpm;
  }
  EXPECT_NEAR(thrust / (a.mass_kg * g0), 1.0, 1e-15);
  EXPECT_EQ(a.rotors[0].spin, -a.rotors[1].spin);
  EXPECT_EQ(a.rotors[0].hub_m[2], -a.rotors[1].hub_m[2]);  // at the two wing tips
  EXPECT_EQ(a.inertia_kg_m2[1], a.inertia_kg_m2[3]);          // symmetric I_xy
  EXPECT_EQ(s.control.law, ControlLaw::tiltrotor);
  // 000 §3.2: captive (all six DOFs held) trim by collective, then the descent.
  ASSERT_EQ(s.mission.phases.size(), 2u);
  EXPECT_EQ(s.mission.phases[0].kind, PhaseKind::captive_trim);
  EXPECT_EQ(s.mission.phases[0].trim_by, TrimBy::collective);
  for (const DofMode dof : s.mission.phases[0].dofs) EXPECT_EQ(dof, DofMode::fixed);
  for (const DofMode dof : s.mission.phases[1].dofs) EXPECT_EQ(dof, DofMode::free);
  EXPECT_EQ(s.mission.phases[0].until.kind, PhaseEnd::lift_balanced);
  EXPECT_EQ(s.mission.phases[1].kind, PhaseKind::descent);
  EXPECT_EQ(s.time.steps, 1900);  // the laptop tier: 38 s at 0.02 s (to t* 740)
  EXPECT_EQ(s.solver.rotor_model, RotorModel::actuator_disk);
}

// NASA TM-81232's rotor: two untwisted, untapered NACA 0012 blades of aspect ratio 6, R 1.143 m,
// 8 deg at 1250 rpm; T = A n^2 gives the measured C_T 0.00459 at the solver's density 1.247.
TEST(ScenarioConfigs, CaradonnaTungRotorIsTheReportsModelRotor) {
  testing::TempDir dir;
  const auto file = dir.write("uses_ct.yaml", "name: t\naircraft: " + (configs_dir / "aircraft" / "caradonna_tung.yaml").string() +
                                                  "\ntime: {dt_s: 0.01, steps: 1}\n");
  const Aircraft a = load_scenario(file).aircraft;
  ASSERT_EQ(a.rotors.size(), 1u);
  const RotorSpec& r = a.rotors.front();
  EXPECT_EQ(r.name, "CT");
  EXPECT_EQ(r.blades, 2);
  EXPECT_EQ(r.radius_m, 1.143);
  EXPECT_NEAR(r.radius_m / r.root_chord_m, 6.0, 1e-12);
  EXPECT_EQ(r.root_chord_m, r.tip_chord_m);
  EXPECT_EQ(r.twist_rad, 0.0);
  EXPECT_NEAR(r.collective_rad, 8.0 * std::numbers::pi / 180.0, 1e-15);
  EXPECT_EQ(r.hover_rpm, 1250.0);
  EXPECT_EQ(r.airfoil, "naca0012");
  const double omega_r = r.hover_rpm * std::numbers::pi / 30.0 * r.radius_m;
  const double ct = a.thrust_coefficient_n_per_rpm2 * r.hover_rpm * r.hover_rpm /
                    (1.247 * std::numbers::pi * r.radius_m * r.radius_m * omega_r * omega_r);
  EXPECT_NEAR(ct, 0.00459, 0.00459 * 2e-4);
}

TEST(ScenarioConfigs, EveryStudyFileIsTheLaptopTierAndHasAResolvedTier) {
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(configs_dir / "studies")) {
    SCOPED_TRACE(entry.path().string());
    const Scenario laptop = load_scenario(entry.path());
    EXPECT_EQ(laptop, load_scenario(entry.path(), {.tier = "laptop"}));
    EXPECT_EQ(laptop.solver.rotor_model, RotorModel::actuator_disk);
    EXPECT_EQ(laptop.solver.euler.mesh_preset, "coarse");
    EXPECT_EQ(laptop.solver.ranks, 2);
    EXPECT_EQ(laptop.time.dt_s, 0.02);
    const Scenario resolved = load_scenario(entry.path(), {.tier = "resolved"});
    EXPECT_EQ(resolved.solver.rotor_model, RotorModel::resolved);
    EXPECT_EQ(resolved.solver.ranks, 16);
    EXPECT_LT(resolved.time.dt_s, 1e-3);
    EXPECT_EQ(resolved.mission, laptop.mission);  // the same flight, flown by another method
    ++files;
  }
  EXPECT_EQ(files, 27);  // 000: 2, 001: 3 stops + 8 captive lift speeds (Fig. 14), 003: 14
}

TEST(ScenarioConfigs, DescentRatesAreTheStudysFractionsOfTheSpeedOfSound) {
  const Scenario slow = load_scenario(configs_dir / "studies" / "000_descent_002.yaml");
  const Scenario fast = load_scenario(configs_dir / "studies" / "000_descent_004.yaml");
  EXPECT_DOUBLE_EQ(slow.mission.phases[1].descent_rate_m_s, 0.02 * 340.29);  // 6.8 m/s, 1340 ft/min
  EXPECT_DOUBLE_EQ(fast.mission.phases[1].descent_rate_m_s, 0.04 * 340.29);
  EXPECT_EQ(load_scenario(configs_dir / "studies" / "000_descent_004.yaml", {.tier = "resolved"}).time.steps, 95000);  // 38 s at 4e-4 s
}

TEST(ScenarioConfigs, RotorStopStudiesDifferWhereThePaperDoes) {
  const Scenario flu = load_scenario(configs_dir / "studies" / "001_flu_stop.yaml");
  const Scenario limited = load_scenario(configs_dir / "studies" / "001_flu_fll_stop_limited.yaml");
  const Scenario unlimited = load_scenario(configs_dir / "studies" / "001_flu_fll_stop_unlimited.yaml");
  // Captive spin-up and trim, hover until stable, the stop.
  for (const Scenario* s : {&flu, &limited, &unlimited}) {
    ASSERT_EQ(s->mission.phases.size(), 3u);
    EXPECT_EQ(s->mission.phases[0].kind, PhaseKind::captive_trim);
    EXPECT_EQ(s->mission.phases[1].until.kind, PhaseEnd::stable);
  }
  EXPECT_EQ(flu.mission.phases[2].stop_rotors, (std::vector<std::string>{"FLU"}));
  EXPECT_EQ(limited.mission.phases[2].stop_rotors, (std::vector<std::string>{"FLU", "FLL"}));
  EXPECT_EQ(unlimited.mission.phases[2].stop_rotors, (std::vector<std::string>{"FLU", "FLL"}));
  EXPECT_TRUE(flu.control.rpm_limited);
  EXPECT_TRUE(limited.control.rpm_limited);
  EXPECT_FALSE(unlimited.control.rpm_limited);
  EXPECT_EQ(limited.control.rpm_max, 4000.0);
  EXPECT_EQ(limited.control.law, ControlLaw::octorotor_pd);
  EXPECT_EQ(limited.time.steps, 600);  // 12 s at 0.02 s (laptop tier)
  EXPECT_EQ(flu.mission.phases[1].altitude_m, 0.5);
}

TEST(ScenarioConfigs, TurnStudiesCoverSevenHeadwindsInBothTurnModes) {
  int files = 0;
  for (const char* mode : {"accelerating", "constant_speed"}) {
    for (int wind = 0; wind <= 60; wind += 10) {
      char name[96];
      std::snprintf(name, sizeof name, "003_%s_turn_headwind_%02dkmh.yaml", mode, wind);
      SCOPED_TRACE(name);
      const Scenario s = load_scenario(configs_dir / "studies" / name);
      // 003 Table 2: u = -wind km/h.
      EXPECT_NEAR(s.wind.velocity_m_s[0], -wind / 3.6, 1e-12);
      EXPECT_EQ(s.wind.velocity_m_s[1], 0.0);
      ASSERT_EQ(s.mission.phases.size(), 4u);  // captive spin-up and trim first
      EXPECT_EQ(s.mission.phases[0].kind, PhaseKind::captive_trim);
      const MissionPhase& forward = s.mission.phases[1];
      const MissionPhase& turn = s.mission.phases[2];
      EXPECT_EQ(forward.kind, PhaseKind::forward);
      EXPECT_NEAR(forward.speed_m_s, 60.0 / 3.6, 1e-12);
      EXPECT_EQ(forward.until.kind, PhaseEnd::speed_reached);
      EXPECT_NEAR(forward.until.value, 2.0 / 3.6, 1e-15);  // within 2 km/h
      EXPECT_EQ(turn.kind, PhaseKind::turn);
      EXPECT_EQ(turn.turn_mode, std::string(mode) == "accelerating" ? TurnMode::accelerating : TurnMode::constant_speed);
      EXPECT_EQ(turn.turn_yaw, TurnYaw::held);  // the papers' law: coordinated yaw is opt-in (issue 19)
      EXPECT_NEAR(turn.roll_rad, -30.0 * std::numbers::pi / 180.0, 1e-15);  // toward -z
      EXPECT_EQ(turn.until.kind, PhaseEnd::yaw_beyond);
      EXPECT_NEAR(turn.until.value, std::numbers::pi / 2.0, 1e-15);
      ++files;
    }
  }
  EXPECT_EQ(files, 14);
}

}  // namespace
}  // namespace flightsim::scenario
