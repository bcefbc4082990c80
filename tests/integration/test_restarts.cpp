// SPDX-License-Identifier: MIT
// Long runs survive (issue 22), through the real launcher, MPI ranks, DDS and recorder: a
// closed-loop mission on the solver fixture (restart_mission.yaml) is flown once whole; then
// kill -9 of one process (a solver rank, mpirun, dynamics_svc, control_svc, the recorder) at a
// random step under --restarts 1 (dynamics_svc and control_svc rejoin the running run, the
// others restart it from a checkpoint), and Ctrl-C followed by `flightsim resume`, each finish with
// trajectory.csv and control.csv byte-identical to the whole flight's and a recording holding
// every step once; so does a run whose services are killed the moment a checkpoint is on disk.
// `resume` refuses a folder without a checkpoint or of another scenario
// (exit 2, nothing changed) and passes over a damaged checkpoint, naming it.
#include <gtest/gtest.h>

#include <signal.h>

#include <cstdio>
#include <fstream>
#include <iostream>
#include <random>
#include <regex>
#include <thread>

#include "run_helpers.hpp"
#include "scenario/load_scenario.hpp"

namespace flightsim {
namespace {
namespace fs = std::filesystem;
using namespace std::chrono_literals;
using testing::read_file;

const fs::path mission = fs::path(FLIGHTSIM_TEST_DIR) / "restart_mission.yaml";

using testing::command_output;
std::size_t lines(const fs::path& file) { return testing::line_count(file); }

std::string flightsim(const std::string& args) {
  return command_output(std::string(FLIGHTSIM_BIN_DIR) + "/flightsim " + args + " 2>&1");
}

class Restarts : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    whole_ = new fs::path(testing::temp_folder("restart-whole"));
    const testing::LauncherRun run = testing::start_launcher(mission, *whole_, testing::unique_run_id("whole"));
    ASSERT_EQ(testing::wait_launcher(run, 120s), 0) << read_file(run.output);
  }
  static void TearDownTestSuite() { delete whole_; }

  // The folder's flight equals the whole one, byte for byte, and its recording has every step once.
  static void expect_same_flight(const fs::path& out) {
    const scenario::Scenario s = scenario::load_scenario(mission);
    for (const char* file : {"trajectory.csv", "control.csv"}) {
      const std::string a = read_file(*whole_ / file), b = read_file(out / file);
      EXPECT_EQ(lines(*whole_ / file), static_cast<std::size_t>(s.time.steps) + 2) << file;
      EXPECT_TRUE(a == b) << file << " differs from the uninterrupted run's (" << lines(out / file) << " lines)";
    }
    EXPECT_EQ(testing::recorded_messages(out / "recording.mcap", "state"), s.time.steps + 1);
    EXPECT_EQ(testing::recorded_messages(out / "recording.mcap", "rotor_cmd"), s.time.steps + 1);
    EXPECT_EQ(testing::recorded_messages(out / "recording.mcap", "forces"), 2 * s.time.steps);
  }

  static fs::path* whole_;
};
fs::path* Restarts::whole_ = nullptr;

class KillAndRestart : public Restarts, public ::testing::WithParamInterface<std::string> {};

INSTANTIATE_TEST_SUITE_P(Restarts, KillAndRestart,
                         ::testing::Values("solver_fixture", "mpirun", "dynamics_svc", "control_svc", "recorder"));

TEST_P(KillAndRestart, TheRunGoesOnFromItsCheckpointToTheSameFlight) {
  const std::string program = GetParam();
  std::mt19937 random(std::random_device{}());
  const std::size_t kill_after = std::uniform_int_distribution<std::size_t>(300, 3000)(random);
  const std::string run_id = testing::unique_run_id("restart-" + program);
  const fs::path out = testing::temp_folder("restart-" + program);
  // dynamics_svc and control_svc rejoin the running run (DESIGN §2); a solver rank, mpirun or the
  // recorder restart the whole run from its newest checkpoint. A rejoin that does not bring the
  // run back (2 of 34 under load before the rejoin left shared memory out and the launcher's
  // cover outlasted the killed participant's lease, 0 of 50 since; README) falls back to the
  // whole-run restart: a second restart is allowed, and the test says when it was used.
  const bool rejoins = program == "dynamics_svc" || program == "control_svc";
  const testing::LauncherRun run = testing::start_launcher(mission, out, run_id, {"--restarts", rejoins ? "2" : "1"});
  const auto deadline = std::chrono::steady_clock::now() + 60s;
  while (lines(out / "trajectory.csv") < kill_after && testing::launcher_running(run) &&
         std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(5ms);
  const pid_t victim = testing::find_run_process(run_id, program);
  ASSERT_NE(victim, 0) << "no " << program << " of run " << run_id << "\n" << read_file(run.output);
  ASSERT_EQ(kill(victim, SIGKILL), 0);
  const int code = testing::wait_launcher(run, 120s);
  const std::string text = read_file(run.output);
  ASSERT_EQ(code, 0) << "killed after " << kill_after << " rows\n" << text;
  const bool fell_back = rejoins && text.find("restart 2 from step") != std::string::npos;
  if (rejoins) {
    EXPECT_NE(text.find("restart 1: " + program + " rejoined at step"), std::string::npos) << text;
    EXPECT_EQ(text.find("restart 1 from"), std::string::npos) << "the whole run was restarted\n" << text;
    if (fell_back) std::cout << "the rejoin did not bring the run back; the whole run was restarted:\n" << text;
  } else {
    EXPECT_NE(text.find("restart 1 from step"), std::string::npos) << text;
  }
  const std::string summary = read_file(out / "summary.json");
  EXPECT_NE(summary.find("\"outcome\": \"completed\""), std::string::npos) << summary;
  EXPECT_TRUE(std::regex_search(summary, std::regex("\"restarts\": \\[\\{\"failed_at_step\": \\d+, \"cause\": \"[^\"]*" +
                                                    std::string(program == "solver_fixture" || program == "mpirun"
                                                                    ? "solver_ranks" : program) +
                                                    "[^\"]*\", \"resumed_from\": -?\\d+, \"restarted\": \"" +
                                                    (rejoins ? program : std::string("every process")) + "\"\\}" +
                                                    (fell_back ? "," : "\\]"))))
      << summary;
  SCOPED_TRACE("killed " + program + " after " + std::to_string(kill_after) + " trajectory rows");
  expect_same_flight(out);
  EXPECT_TRUE(testing::wait_gone(run_id, 5s).empty());
}

// Killed the moment its checkpoint is on disk, a service's CSV rows up to it must be there too
// (they are written through a buffer): dynamics_svc after the checkpoint of step 1000, then
// control_svc after the one of step 2000. Their rejoin points are taken away first, so the
// launcher cannot restart them alone: it says so and restarts the whole run.
TEST_F(Restarts, KilledRightAfterACheckpointTheCsvFilesStillReachIt) {
  const std::string run_id = testing::unique_run_id("kill-at-checkpoint");
  const fs::path out = testing::temp_folder("kill-at-checkpoint");
  const testing::LauncherRun run = testing::start_launcher(mission, out, run_id, {"--restarts", "2"});
  for (const auto& [program, part] : {std::pair<std::string, std::string>{"dynamics_svc", "step_0000001000/dynamics.ckpt"},
                                      std::pair<std::string, std::string>{"control_svc", "step_0000002000/control.ckpt"}}) {
    const auto deadline = std::chrono::steady_clock::now() + 90s;
    while (!fs::exists(out / "checkpoints" / part) && testing::launcher_running(run) &&
           std::chrono::steady_clock::now() < deadline)
      std::this_thread::sleep_for(1ms);
    const pid_t victim = testing::find_run_process(run_id, program);
    ASSERT_NE(victim, 0) << "no " << program << "\n" << read_file(run.output);
    fs::remove(out / "checkpoints" / "rejoin" / (program + ".ckpt"));
    ASSERT_EQ(kill(victim, SIGKILL), 0);
  }
  const int code = testing::wait_launcher(run, 120s);
  const std::string text = read_file(run.output);
  ASSERT_EQ(code, 0) << text;
  EXPECT_NE(text.find("cannot restart dynamics_svc alone: checkpoint"), std::string::npos) << text;
  EXPECT_NE(text.find("restart 2 from step"), std::string::npos) << text;
  expect_same_flight(out);
}

TEST_F(Restarts, CtrlCStopsAtACheckpointAndResumeFinishesTheSameFlight) {
  const std::string run_id = testing::unique_run_id("stop-resume");
  const fs::path out = testing::temp_folder("stop-resume");
  const testing::LauncherRun run = testing::start_launcher(mission, out, run_id);
  const auto deadline = std::chrono::steady_clock::now() + 60s;
  while (lines(out / "trajectory.csv") < 1200 && testing::launcher_running(run) &&
         std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(5ms);
  ASSERT_EQ(kill(run.pid, SIGINT), 0);
  ASSERT_EQ(testing::wait_launcher(run, 30s), 130) << read_file(run.output);
  const std::string summary = read_file(out / "summary.json");
  std::smatch m;
  ASSERT_TRUE(std::regex_search(summary, m, std::regex("\"outcome\": \"stopped at step (\\d+) with a checkpoint"))) << summary;
  const long stopped = std::stol(m[1].str());
  EXPECT_TRUE(fs::exists(out / "checkpoints" / ("step_" + std::string(10 - m[1].length(), '0') + m[1].str()) / "control.ckpt"));
  EXPECT_EQ(lines(out / "trajectory.csv"), static_cast<std::size_t>(stopped) + 2);
  const std::string resumed = flightsim("resume " + out.string() + " --quiet");
  EXPECT_NE(resumed.find("from the checkpoint of step " + m[1].str()), std::string::npos) << resumed;
  EXPECT_NE(resumed.find("exit 0"), std::string::npos) << resumed;
  expect_same_flight(out);
}

// A cluster's time limit signals every process of the job at once (Slurm: SIGTERM to each, then
// SIGKILL): the launcher, mpirun, the ranks, dynamics_svc, control_svc and the recorder. The run
// still stops at one step with every part of its checkpoint, and the recording reaches it.
TEST_F(Restarts, SigtermToEveryProcessAtOnceStopsAtACheckpointAndResumeFinishesTheSameFlight) {
  const std::string run_id = testing::unique_run_id("sigterm-all");
  const fs::path out = testing::temp_folder("sigterm-all");
  const testing::LauncherRun run = testing::start_launcher(mission, out, run_id);
  std::mt19937 random(std::random_device{}());
  const std::size_t stop_after = std::uniform_int_distribution<std::size_t>(300, 3000)(random);
  const auto deadline = std::chrono::steady_clock::now() + 60s;
  while (lines(out / "trajectory.csv") < stop_after && testing::launcher_running(run) &&
         std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(5ms);
  for (const char* program : {"mpirun", "solver_fixture", "dynamics_svc", "control_svc", "recorder"})
    ASSERT_NE(testing::find_run_process(run_id, program), 0) << "no " << program << "\n" << read_file(run.output);
  std::vector<pid_t> every = testing::processes_with(run_id);  // the launcher too (its --run-id)
  ASSERT_GE(every.size(), 7u);
  for (const pid_t pid : every) kill(pid, SIGTERM);
  ASSERT_EQ(testing::wait_launcher(run, 30s), 130) << read_file(run.output);
  const std::string text = read_file(run.output);
  SCOPED_TRACE("signalled after " + std::to_string(stop_after) + " trajectory rows\n" + text);
  EXPECT_EQ(text.find("is not complete"), std::string::npos);
  std::smatch m;
  const std::string summary = read_file(out / "summary.json");
  ASSERT_TRUE(std::regex_search(summary, m, std::regex("\"outcome\": \"stopped at step (\\d+) with a checkpoint"))) << summary;
  const std::string resumed = flightsim("resume " + out.string() + " --quiet");
  EXPECT_NE(resumed.find("from the checkpoint of step " + m[1].str()), std::string::npos) << resumed;
  EXPECT_NE(resumed.find("exit 0"), std::string::npos) << resumed;
  expect_same_flight(out);
}

TEST_F(Restarts, ResumePassesOverADamagedCheckpointNamingIt) {
  const fs::path out = testing::temp_folder("resume-damaged");
  fs::copy(*whole_, out, fs::copy_options::recursive | fs::copy_options::overwrite_existing);
  const fs::path newest = out / "checkpoints" / "step_0000003750" / "dynamics.ckpt";
  ASSERT_TRUE(fs::exists(newest));
  {
    std::fstream f(newest, std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(40);
    f.put('\x5a');
  }
  const std::string text = flightsim("resume " + out.string() + " --quiet");
  EXPECT_NE(text.find(newest.string()), std::string::npos) << text;
  EXPECT_NE(text.find("from the checkpoint of step 3500"), std::string::npos) << text;
  EXPECT_NE(text.find("exit 0"), std::string::npos) << text;
  expect_same_flight(out);
}

TEST_F(Restarts, ResumeRefusesAFolderWithoutCheckpointOrOfAnotherScenarioChangingNothing) {
  const fs::path empty = testing::temp_folder("resume-empty");
  std::string text = flightsim("resume " + empty.string());
  EXPECT_NE(text.find("expected a run folder"), std::string::npos) << text;
  EXPECT_NE(text.find("exit 2"), std::string::npos) << text;

  const fs::path none = testing::temp_folder("resume-none");
  fs::create_directories(none);
  fs::copy_file(*whole_ / "scenario.yaml", none / "scenario.yaml");
  text = flightsim("resume " + none.string());
  EXPECT_NE(text.find("no checkpoint in"), std::string::npos) << text;
  EXPECT_NE(text.find("exit 2"), std::string::npos) << text;

  const fs::path other = testing::temp_folder("resume-other");
  fs::copy(*whole_, other, fs::copy_options::recursive | fs::copy_options::overwrite_existing);
  std::ofstream(other / "scenario.yaml", std::ios::app) << "# edited after the run\n";
  const std::string before = read_file(other / "trajectory.csv");
  text = flightsim("resume " + other.string());
  EXPECT_NE(text.find("from another scenario"), std::string::npos) << text;
  EXPECT_NE(text.find("exit 2"), std::string::npos) << text;
  EXPECT_TRUE(read_file(other / "trajectory.csv") == before);
}

}  // namespace
}  // namespace flightsim
