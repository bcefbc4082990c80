// SPDX-License-Identifier: MIT
// `--set key.path=value` and `--tier NAME`: written into the tree before it is read, so an
// override is validated as the file is, and an issue in it names the override.
#include <gtest/gtest.h>

#include "scenario_test_files.hpp"

namespace flightsim::scenario {
namespace {

using testing::minimal_scenario_head;

struct Overrides : ::testing::Test {
  testing::TempDir dir;
  std::filesystem::path file = dir.write("s.yaml", minimal_scenario_head() +
                                                       "solver: {ranks: 2}\n"
                                                       "mission:\n  phases:\n"
                                                       "    - {name: a, kind: hover, altitude_m: 1, until: {after_s: 1}}\n"
                                                       "    - {name: b, kind: hover, altitude_m: 2}\n"
                                                       "control: {law: octorotor_pd, octorotor_pd: {roll: {kp: 1, kd: 1}, "
                                                       "pitch: {kp: 1, kd: 1}, yaw: {kp: 1, kd: 1}, altitude: {kp: 1, kd: 1}, "
                                                       "climb_rate: {kp: 1, kd: 1}, speed: {kp: 1, kd: 0}}}\n"
                                                       "tiers:\n  laptop: {}\n"
                                                       "  big: {solver.ranks: 16, time.dt_s: 0.001}\n");
  std::vector<Issue> issues(const LoadOptions& options) {
    try {
      (void)load_scenario(file, options);
    } catch (const ScenarioError& e) {
      return e.issues();
    }
    ADD_FAILURE() << "loaded without error";
    return {};
  }
};

TEST_F(Overrides, SetReplacesAValueAndCreatesMissingSections) {
  const Scenario s = load_scenario(file, {.sets = {"solver.ranks=4", "solver.euler.max_inner=7", "time.steps=3",
                                                   "mission.phases.1.altitude_m=2.5", "wind.velocity_m_s=[1, 0, 0]"}});
  EXPECT_EQ(s.solver.ranks, 4);
  EXPECT_EQ(s.solver.euler.dual_time.max_inner, 7);
  EXPECT_EQ(s.time.steps, 3);
  EXPECT_EQ(s.mission.phases[1].altitude_m, 2.5);
  EXPECT_EQ(s.mission.phases[0].altitude_m, 1.0);
  EXPECT_EQ(s.wind.velocity_m_s, (Vec3{1.0, 0.0, 0.0}));
}

TEST_F(Overrides, TheInnerSchemeIsAnEnumerationAndLusgsTakesItsOwnDefaultCfl) {
  const Scenario rk = load_scenario(file);
  EXPECT_EQ(rk.solver.euler.dual_time.inner, solver::InnerScheme::rk2);
  EXPECT_EQ(rk.solver.euler.dual_time.cfl, solver::DualTimeParams{}.cfl);
  const Scenario lu = load_scenario(file, {.sets = {"solver.euler.inner=lusgs"}});
  EXPECT_EQ(lu.solver.euler.dual_time.inner, solver::InnerScheme::lusgs);
  EXPECT_EQ(lu.solver.euler.dual_time.cfl, solver::DualTimeParams::lusgs_default_cfl);
  EXPECT_EQ(load_scenario(file, {.sets = {"solver.euler.inner=lusgs", "solver.euler.cfl=200"}}).solver.euler.dual_time.cfl,
            200.0);
  const auto found = issues({.sets = {"solver.euler.inner=newton"}});
  ASSERT_EQ(found.size(), 1u);
  EXPECT_EQ(found[0].key, "solver.euler.inner");
  EXPECT_NE(found[0].expected.find("newton_krylov"), std::string::npos) << found[0].expected;
}

TEST_F(Overrides, NewtonKrylovTakesLusgsCflAndAKrylovVectorCount) {
  const Scenario nk = load_scenario(file, {.sets = {"solver.euler.inner=newton_krylov", "solver.euler.krylov_vectors=12"}});
  EXPECT_EQ(nk.solver.euler.dual_time.inner, solver::InnerScheme::newton_krylov);
  EXPECT_EQ(nk.solver.euler.dual_time.cfl, solver::DualTimeParams::lusgs_default_cfl);
  EXPECT_EQ(nk.solver.euler.dual_time.krylov_vectors, 12);
  EXPECT_EQ(load_scenario(file).solver.euler.dual_time.krylov_vectors, solver::DualTimeParams{}.krylov_vectors);
  for (const char* bad : {"solver.euler.krylov_vectors=0", "solver.euler.krylov_vectors=2.5"}) {
    const auto found = issues({.sets = {bad}});
    ASSERT_EQ(found.size(), 1u) << bad;
    EXPECT_EQ(found[0].key, "solver.euler.krylov_vectors") << bad;
  }
}

TEST_F(Overrides, MultigridCorrectsLusgsWithThreeLevelsAtMost) {
  const Scenario mg = load_scenario(file, {.sets = {"solver.euler.inner=lusgs", "solver.euler.multigrid_levels=3"}});
  EXPECT_EQ(mg.solver.euler.dual_time.multigrid_levels, 3);
  EXPECT_EQ(load_scenario(file).solver.euler.dual_time.multigrid_levels, 0);
  for (const auto& bad : std::vector<std::vector<std::string>>{
           {"solver.euler.inner=lusgs", "solver.euler.multigrid_levels=4"},
           {"solver.euler.inner=lusgs", "solver.euler.multigrid_levels=-1"},
           {"solver.euler.inner=rk2", "solver.euler.multigrid_levels=1"}}) {
    const auto found = issues({.sets = bad});
    ASSERT_EQ(found.size(), 1u) << bad[1];
    EXPECT_EQ(found[0].key, "solver.euler.multigrid_levels") << bad[0];
  }
  const auto rk2 = issues({.sets = {"solver.euler.inner=rk2", "solver.euler.multigrid_levels=1"}});
  ASSERT_EQ(rk2.size(), 1u);
  EXPECT_NE(rk2[0].expected.find("lusgs"), std::string::npos) << rk2[0].expected;
}

TEST_F(Overrides, AnEmptyValueRemovesTheKey) {
  // The file's `time.steps: 10` gone, duration_s may take its place (the two exclude each other).
  const Scenario s = load_scenario(file, {.sets = {"time.steps=", "time.duration_s=0.006"}});
  EXPECT_EQ(s.time.steps, 3);
  const auto found = issues({.sets = {"time.steps="}});  // neither left
  ASSERT_EQ(found.size(), 1u);
  EXPECT_EQ(found[0].key, "time");
}

TEST_F(Overrides, TierAppliesItsKeysAndTheLaterSetWins) {
  EXPECT_EQ(load_scenario(file).solver.ranks, 2);
  EXPECT_EQ(load_scenario(file, {.tier = "laptop"}), load_scenario(file));
  const Scenario big = load_scenario(file, {.tier = "big"});
  EXPECT_EQ(big.solver.ranks, 16);
  EXPECT_EQ(big.time.dt_s, 0.001);
  EXPECT_EQ(load_scenario(file, {.tier = "big", .sets = {"solver.ranks=3"}}).solver.ranks, 3);
}

TEST_F(Overrides, AValueOfTheWrongKindNamesTheOverride) {
  const auto found = issues({.sets = {"solver.ranks=many"}});
  ASSERT_EQ(found.size(), 1u);
  EXPECT_EQ(found[0].file, "--set solver.ranks=many");
  EXPECT_EQ(found[0].line, 0);
  EXPECT_EQ(found[0].key, "solver.ranks");
  EXPECT_EQ(found[0].found, "'many'");
  EXPECT_EQ(format_issue(found[0]).rfind("--set solver.ranks=many: solver.ranks: expected an integer", 0), 0u)
      << format_issue(found[0]);
}

TEST_F(Overrides, AnUnknownKeyGetsDidYouMean) {
  auto found = issues({.sets = {"solver.rnaks=4"}});
  ASSERT_EQ(found.size(), 1u);
  EXPECT_EQ(found[0].file, "--set solver.rnaks=4");
  EXPECT_EQ(found[0].expected, "a known key");
  EXPECT_NE(found[0].hint.find("did you mean 'ranks'?"), std::string::npos) << found[0].hint;
  found = issues({.sets = {"solvr.ranks=4"}});  // a whole new section
  ASSERT_EQ(found.size(), 1u);
  EXPECT_EQ(found[0].key, "solvr");
  EXPECT_NE(found[0].hint.find("did you mean 'solver'?"), std::string::npos) << found[0].hint;
}

TEST_F(Overrides, PathsThatCannotBeFollowedAndMalformedSetsAreIssues) {
  auto found = issues({.sets = {"mission.phases.5.altitude_m=1"}});
  ASSERT_EQ(found.size(), 1u);
  EXPECT_EQ(found[0].expected, "an index below 2 into mission.phases");
  found = issues({.sets = {"solver.ranks.x=1"}});
  ASSERT_EQ(found.size(), 1u);
  EXPECT_EQ(found[0].file, "--set solver.ranks.x=1");
  found = issues({.sets = {"no_equals_sign"}});
  ASSERT_EQ(found.size(), 1u);
  EXPECT_EQ(found[0].expected, "key.path=value, e.g. solver.ranks=4");
}

TEST_F(Overrides, AnUnknownTierListsTheFilesTiers) {
  const auto found = issues({.tier = "huge"});
  ASSERT_EQ(found.size(), 1u);
  EXPECT_EQ(found[0].file, file);
  EXPECT_EQ(found[0].expected, "a tier 'huge' (--tier)");
  EXPECT_EQ(found[0].found, "tiers [laptop, big]");
}

TEST_F(Overrides, AnIssueInTheFileItselfKeepsItsLine) {
  file = dir.write("bad.yaml", minimal_scenario_head() + "solver: {ranks: 0}\n");
  const auto found = issues({.sets = {"solver.model=euler"}});
  ASSERT_EQ(found.size(), 1u);
  EXPECT_EQ(found[0].file, file);
  EXPECT_EQ(found[0].line, 4);
  EXPECT_EQ(found[0].key, "solver.ranks");
}

}  // namespace
}  // namespace flightsim::scenario
