// SPDX-License-Identifier: MIT
// Faults (issue 2, item 9): kill -9 of any one process mid-run stops the rest within the
// configured timeout, the launcher says which one failed, and no process is left behind.
#include <gtest/gtest.h>

#include <signal.h>

#include <cstdio>
#include <fstream>
#include <thread>

#include "run_helpers.hpp"
#include "scenario/load_scenario.hpp"

namespace flightsim {
namespace {
namespace fs = std::filesystem;
using namespace std::chrono_literals;
using testing::read_file;

const fs::path long_scenario = fs::path(FLIGHTSIM_TEST_DIR) / "loop_long.yaml";

// Lines of the trajectory so far: the run is really stepping once this grows.
std::size_t trajectory_lines(const fs::path& out) { return testing::line_count(out / "trajectory.csv"); }

struct Started {
  testing::LauncherRun launcher;
  fs::path out;
  std::string run_id;
};

Started start_and_wait_for_steps(const std::string& name) {
  Started s;
  s.run_id = testing::unique_run_id(name);
  s.out = testing::temp_folder(name);
  s.launcher = testing::start_launcher(long_scenario, s.out, s.run_id);
  const auto deadline = std::chrono::steady_clock::now() + 60s;
  while (trajectory_lines(s.out) < 50 && testing::launcher_running(s.launcher) &&
         std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(50ms);
  }
  return s;
}

class KillOneProcess : public ::testing::TestWithParam<std::pair<std::string, std::string>> {};

// (program to kill, process name the launcher must blame)
INSTANTIATE_TEST_SUITE_P(Faults, KillOneProcess,
                         ::testing::Values(std::pair<std::string, std::string>{"dynamics_svc", "dynamics_svc"},
                                           std::pair<std::string, std::string>{"control_svc", "control_svc"},
                                           std::pair<std::string, std::string>{"solver_fixture", "solver_ranks"},
                                           std::pair<std::string, std::string>{"mpirun", "solver_ranks"}),
                         [](const auto& info) { return info.param.first; });

TEST_P(KillOneProcess, LauncherStopsTheRestAndNamesIt) {
  const auto [program, blamed] = GetParam();
  const scenario::Scenario sc = scenario::load_scenario(long_scenario);
  const Started s = start_and_wait_for_steps("kill-" + program);
  ASSERT_GE(trajectory_lines(s.out), 50u) << read_file(s.launcher.output);
  const pid_t victim = testing::find_run_process(s.run_id, program);
  ASSERT_NE(victim, 0) << "no " << program << " process of run " << s.run_id;
  ASSERT_EQ(kill(victim, SIGKILL), 0);

  // Everything must be down within the peer timeout plus the launcher's stop grace.
  const auto limit = std::chrono::milliseconds(static_cast<int>(1000 * sc.bus.peer_timeout_s)) + 3s + 5s;
  const int code = testing::wait_launcher(s.launcher, limit);
  const std::string text = read_file(s.launcher.output);
  EXPECT_EQ(code, 1) << text;
  EXPECT_NE(text.find(blamed), std::string::npos) << text;
  EXPECT_TRUE(testing::wait_gone(s.run_id, 5s).empty()) << "processes left behind for run " << s.run_id;
  const std::string summary = read_file(s.out / "summary.json");
  EXPECT_NE(summary.find("\"outcome\": \"failed: "), std::string::npos) << summary;
}

// Ctrl-C stops the run at its next step with a checkpoint (test_restarts.cpp resumes one).
TEST(Faults, CtrlCStopsEverythingWithStatus130) {
  const Started s = start_and_wait_for_steps("ctrl-c");
  ASSERT_GE(trajectory_lines(s.out), 50u) << read_file(s.launcher.output);
  ASSERT_EQ(kill(s.launcher.pid, SIGINT), 0);
  EXPECT_EQ(testing::wait_launcher(s.launcher, 15s), 130) << read_file(s.launcher.output);
  EXPECT_TRUE(testing::wait_gone(s.run_id, 5s).empty());
  EXPECT_NE(read_file(s.out / "summary.json").find("\"outcome\": \"stopped at step "), std::string::npos)
      << read_file(s.out / "summary.json");
}

// A second Ctrl-C does not wait for the checkpoint.
TEST(Faults, ASecondCtrlCStopsAtOnce) {
  const Started s = start_and_wait_for_steps("ctrl-c-twice");
  ASSERT_GE(trajectory_lines(s.out), 50u) << read_file(s.launcher.output);
  ASSERT_EQ(kill(s.launcher.pid, SIGINT), 0);
  ASSERT_EQ(kill(s.launcher.pid, SIGINT), 0);
  EXPECT_EQ(testing::wait_launcher(s.launcher, 15s), 130) << read_file(s.launcher.output);
  EXPECT_TRUE(testing::wait_gone(s.run_id, 5s).empty());
}

TEST(Faults, KillingTheLauncherLeavesNothingBehind) {
  const scenario::Scenario sc = scenario::load_scenario(long_scenario);
  const Started s = start_and_wait_for_steps("kill-launcher");
  ASSERT_GE(trajectory_lines(s.out), 50u) << read_file(s.launcher.output);
  ASSERT_EQ(kill(s.launcher.pid, SIGKILL), 0);
  testing::wait_launcher(s.launcher, 5s);  // reap it
  const auto limit = std::chrono::milliseconds(static_cast<int>(1000 * sc.bus.peer_timeout_s)) + 10s;
  EXPECT_TRUE(testing::wait_gone(s.run_id, limit).empty()) << "processes left behind for run " << s.run_id;
}

// The viewer only reads the bus: killed mid-run, the flight goes on to the end, and the video it
// could not close is drawn again, whole, from the recording.
TEST(Faults, KilledViewerLeavesTheFlightRunningAndTheVideoIsDrawnAgain) {
  const fs::path scenario_file = fs::path(FLIGHTSIM_TEST_DIR) / "viewer_kill.yaml";
  const scenario::Scenario sc = scenario::load_scenario(scenario_file);
  const std::string run_id = testing::unique_run_id("kill-viewer");
  const fs::path out = testing::temp_folder("kill-viewer");
  const testing::LauncherRun launcher = testing::start_launcher(scenario_file, out, run_id);
  const auto deadline = std::chrono::steady_clock::now() + 60s;
  pid_t viewer = 0;
  while ((trajectory_lines(out) < 200 || viewer == 0) && testing::launcher_running(launcher) &&
         std::chrono::steady_clock::now() < deadline) {
    viewer = testing::find_run_process(run_id, "viewer_svc");
    std::this_thread::sleep_for(20ms);
  }
  ASSERT_NE(viewer, 0) << read_file(launcher.output);
  ASSERT_LT(trajectory_lines(out), static_cast<std::size_t>(sc.time.steps)) << "the flight ended before the kill";
  ASSERT_EQ(kill(viewer, SIGKILL), 0);
  const int code = testing::wait_launcher(launcher, 120s);
  const std::string text = read_file(launcher.output);
  EXPECT_EQ(code, 0) << text;
  EXPECT_NE(text.find("viewer_svc"), std::string::npos) << text;
  EXPECT_NE(text.find("drawing flight.mp4 again"), std::string::npos) << text;
  EXPECT_EQ(trajectory_lines(out), static_cast<std::size_t>(sc.time.steps) + 2) << "header + steps 0..N";
  EXPECT_NE(read_file(out / "summary.json").find("\"outcome\": \"completed\""), std::string::npos);
  // Frames every 1 / (fps dt) = 4 steps of state: steps 0, 4, ..., 1500.
  const std::string probe = testing::command_output("ffprobe -v error -count_frames -select_streams v:0 -show_entries "
                                                 "stream=codec_name,nb_read_frames -of default=nw=1 " + (out / "flight.mp4").string());
  EXPECT_NE(probe.find("codec_name=h264"), std::string::npos) << probe;
  EXPECT_NE(probe.find("nb_read_frames=376"), std::string::npos) << probe;
  EXPECT_TRUE(testing::wait_gone(run_id, 5s).empty());
}

}  // namespace
}  // namespace flightsim
