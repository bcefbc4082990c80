// SPDX-License-Identifier: MIT
// The step protocol of DESIGN §2 between real processes, through the launcher: the solver
// fixture on 2 MPI ranks, dynamics_svc and control_svc, on loopback DDS. The test process
// is an outside subscriber on the run's partition, as a user's tool would be.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>

#include <sys/wait.h>
#include <map>
#include <sstream>

#include "bus/reader.hpp"
#include "run_helpers.hpp"
#include "scenario/load_scenario.hpp"

namespace flightsim {
namespace {
namespace fs = std::filesystem;
using namespace std::chrono_literals;
using testing::read_file;

const fs::path loop_scenario = fs::path(FLIGHTSIM_TEST_DIR) / "loop_100.yaml";

struct Row {
  std::int64_t step;
  std::vector<double> values;  // time, x, y, z, vx, vy, vz, qw, qx, qy, qz, ...
};

std::vector<Row> read_trajectory(const fs::path& file) {
  std::istringstream in(read_file(file));
  std::string line;
  std::getline(in, line);  // header
  std::vector<Row> rows;
  while (std::getline(in, line)) {
    std::istringstream fields(line);
    std::string field;
    Row row{};
    std::getline(fields, field, ',');
    row.step = std::stoll(field);
    while (std::getline(fields, field, ',')) row.values.push_back(std::stod(field));
    rows.push_back(row);
  }
  return rows;
}

// The launcher's run of loop_100.yaml, observed on the bus.
struct ObservedRun {
  int exit_code = -1;
  std::string launcher_output;
  fs::path out;
  std::map<int, std::vector<std::int64_t>> force_steps_by_rank;  // arrival order
};

ObservedRun run_observed(const std::string& name) {
  const scenario::Scenario s = scenario::load_scenario(loop_scenario);
  ObservedRun result;
  const std::string run_id = testing::unique_run_id(name);
  bus::Participant observer({s.bus.domain_id, run_id, "test_observer"});
  bus::Reader<msg::Forces> forces(observer);
  result.out = testing::temp_folder(name);
  const auto launcher = testing::start_launcher(loop_scenario, result.out, run_id);
  result.exit_code = testing::wait_launcher(launcher, 90s);
  result.launcher_output = read_file(launcher.output);
  const std::size_t expected = static_cast<std::size_t>(s.time.steps * s.solver.ranks);
  std::size_t got = 0;
  while (got < expected) {
    auto f = forces.pop(2000ms);
    if (!f) break;
    result.force_steps_by_rank[f->rank()].push_back(f->step());
    ++got;
  }
  return result;
}

TEST(LoopIntegration, EveryStepArrivesInOrderFromEveryRankAndTrajectoryIsAnalytic) {
  const scenario::Scenario s = scenario::load_scenario(loop_scenario);
  ASSERT_EQ(s.solver.ranks, 2);
  ASSERT_EQ(s.time.steps, 100);
  const ObservedRun run = run_observed("loop");
  ASSERT_EQ(run.exit_code, 0) << run.launcher_output;

  // Every rank's forces, every step, in order, once.
  ASSERT_EQ(run.force_steps_by_rank.size(), 2u);
  for (const auto& [rank, steps] : run.force_steps_by_rank) {
    ASSERT_EQ(steps.size(), 100u) << "rank " << rank;
    for (std::int64_t n = 0; n < 100; ++n) EXPECT_EQ(steps[n], n) << "rank " << rank;
  }

  // The known load (tests/fixtures/fixture_load.hpp): body thrust from two symmetric rotors
  // along +y plus a constant force and a yaw moment. The fixture starts at hover_rpm and
  // applies control_svc's open-loop rpm from step 1, so the vertical acceleration changes
  // once; the scheme of eqs. 7–8 is exact for piecewise-constant force.
  const auto& a = s.aircraft;
  auto thrust = [&](double rpm) { return 2.0 * a.thrust_coefficient_n_per_rpm2 * rpm * rpm; };
  const double m = a.mass_kg, g = s.dynamics.gravity_m_s2, dt = s.time.dt_s;
  const double fy = s.solver.fixture.force_body_n[1];
  const double a0 = (thrust(a.rotors[0].hover_rpm) + fy) / m - g;
  const double a1 = (thrust(s.control.open_loop.rpm) + fy) / m - g;
  const double y0 = s.initial.position_m[1];
  const double alpha = s.solver.fixture.moment_body_nm[1] / a.inertia_kg_m2[4];  // about body y

  const auto rows = read_trajectory(run.out / "trajectory.csv");
  ASSERT_EQ(rows.size(), 101u);
  for (const Row& row : rows) {
    const double t = row.step * dt;
    const double y1 = y0 + 0.5 * a0 * dt * dt, v1 = a0 * dt;
    const double tau = t - dt;
    const double y = row.step == 0 ? y0 : y1 + v1 * tau + 0.5 * a1 * tau * tau;
    const double vy = row.step == 0 ? 0.0 : v1 + a1 * tau;
    const double yaw = 0.5 * alpha * t * t;
    EXPECT_NEAR(row.values[0], t, 1e-12);
    EXPECT_NEAR(row.values[2], y, 1e-9 * (1.0 + std::abs(y))) << "step " << row.step;
    EXPECT_NEAR(row.values[5], vy, 1e-9 * (1.0 + std::abs(vy))) << "step " << row.step;
    EXPECT_NEAR(row.values[1], 0.0, 1e-12);
    EXPECT_NEAR(row.values[3], 0.0, 1e-12);
    EXPECT_NEAR(row.values[7], std::cos(0.5 * yaw), 1e-12) << "step " << row.step;  // qw
    EXPECT_NEAR(row.values[9], std::sin(0.5 * yaw), 1e-12) << "step " << row.step;  // qy
  }

  const std::string summary = read_file(run.out / "summary.json");
  EXPECT_NE(summary.find("\"outcome\": \"completed\""), std::string::npos) << summary;
  EXPECT_NE(summary.find("\"steps\": 100"), std::string::npos) << summary;
  // CPU time of every process (wait4), e.g. "solver_ranks": 0.53 (mpirun with its ranks).
  for (const char* who : {"\"solver_ranks\": ", "\"dynamics_svc\": ", "\"control_svc\": "}) {
    const auto at = summary.find(who, summary.find("\"cpu_s\""));
    ASSERT_NE(at, std::string::npos) << who << summary;
    EXPECT_GT(std::stod(summary.substr(at + std::string(who).size())), 0.0) << who;
  }
  for (const char* log : {"logs/dynamics_svc.log", "logs/control_svc.log", "logs/solver_rank_0.log",
                          "logs/solver_rank_1.log", "scenario.yaml"}) {
    EXPECT_TRUE(fs::exists(run.out / log)) << log;
  }
}

TEST(LoopIntegration, RepeatedRunIsBitIdentical) {
  const ObservedRun first = run_observed("repeat-a");
  const ObservedRun second = run_observed("repeat-b");
  ASSERT_EQ(first.exit_code, 0) << first.launcher_output;
  ASSERT_EQ(second.exit_code, 0) << second.launcher_output;
  const std::string a = read_file(first.out / "trajectory.csv");
  const std::string b = read_file(second.out / "trajectory.csv");
  ASSERT_GT(a.size(), 1000u);
  EXPECT_EQ(a, b);  // %.17g round-trips doubles: equal text is equal bits
}

TEST(LoopIntegration, BadScenarioExitsTwoAndCreatesNothing) {
  const fs::path bad = testing::temp_folder("bad-scenario") += ".yaml";
  {
    std::ofstream out(bad);
    out << read_file(loop_scenario) << "\nunknown_top_level_key: 1\n";
  }
  const fs::path out = testing::temp_folder("bad-out");
  const auto launcher = testing::start_launcher(bad, out, testing::unique_run_id("bad"));
  EXPECT_EQ(testing::wait_launcher(launcher, 20s), 2);
  const std::string text = read_file(launcher.output);
  EXPECT_NE(text.find("unknown_top_level_key"), std::string::npos) << text;
  EXPECT_FALSE(fs::exists(out));
}

TEST(LoopIntegration, BadOptionsExitTwoAndHelpExitsZero) {
  auto status = [](const std::string& command) {
    const int raw = std::system((command + " >/dev/null 2>&1").c_str());
    return WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  };
  const std::string bin = FLIGHTSIM_BIN_DIR;
  for (const char* program : {"dynamics_svc", "control_svc", "solver_fixture"}) {
    EXPECT_EQ(status(bin + "/" + program + " --help"), 0) << program;
    EXPECT_EQ(status(bin + "/" + program + " --scenario /nonexistent.yaml --run-id x"), 2) << program;
    EXPECT_EQ(status(bin + "/" + program + " --scenario " + loop_scenario.string()), 2) << program << ": no --run-id";
  }
  EXPECT_EQ(status(bin + "/flightsim --help"), 0);
  EXPECT_EQ(status(bin + "/flightsim run"), 2);
  EXPECT_EQ(status(bin + "/flightsim run " + loop_scenario.string() + " --ranks 0"), 2);
  EXPECT_EQ(status(bin + "/flightsim bench no_such_benchmark"), 2);
}

TEST(LoopIntegration, RefusesToOverwriteAnEarlierRun) {
  const fs::path out = testing::temp_folder("occupied");
  fs::create_directories(out);
  { std::ofstream(out / "precious.txt") << "keep me"; }
  const auto launcher = testing::start_launcher(loop_scenario, out, testing::unique_run_id("occupied"));
  EXPECT_EQ(testing::wait_launcher(launcher, 20s), 2);
  EXPECT_EQ(read_file(out / "precious.txt"), "keep me");
  EXPECT_FALSE(fs::exists(out / "summary.json"));
}

}  // namespace
}  // namespace flightsim
