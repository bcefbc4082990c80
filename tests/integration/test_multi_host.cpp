// SPDX-License-Identifier: MIT
// A run over several hosts (issue 21), across real network separation: four network namespaces
// joined by veth pairs on a bridge stand in for hosts a, b, c, d (198.51.100.1-4; each sees only
// its own interface). `flightsim run --hosts` in a places solver rank 0, the recorder and the viewer on a,
// rank 1 on b (MPI over TCP across the link), dynamics_svc and control_svc on c; mpirun reaches
// b and c through netns_agent.sh where it would use ssh. The trajectory is byte-identical to the
// same scenario on one host, an outside subscriber on d records every step, and a process killed
// on c is reported with its host. Needs root (namespaces); skipped otherwise.
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fstream>
#include <regex>
#include <set>
#include <thread>

#include "bus/multi_host_profile.hpp"
#include "util/checkpoint_file.hpp"
#include "run_helpers.hpp"

namespace flightsim {
namespace {
namespace fs = std::filesystem;
using namespace std::chrono_literals;
using testing::read_file;

const fs::path here = FLIGHTSIM_TEST_DIR;
const std::string bin = FLIGHTSIM_BIN_DIR;
const fs::path scenario = here / "loop_100.yaml";

std::string& prefix() {
  static std::string p = "fsh" + std::to_string(getpid() % 100000) + "n";
  return p;
}
std::string ns(int i) { return prefix() + std::to_string(i); }

class MultiHost : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    if (geteuid() != 0) return;
    const std::string up = testing::command_output(here.string() + "/netns_hosts.sh up " + prefix() + " 4 2>&1");
    ready_ = up.ends_with("exit 0");
    if (!ready_) std::fprintf(stderr, "netns_hosts.sh up failed:\n%s\n", up.c_str());
  }
  static void TearDownTestSuite() {
    if (geteuid() == 0) (void)testing::command_output(here.string() + "/netns_hosts.sh down " + prefix() + " 4 2>&1");
  }
  void SetUp() override {
    if (geteuid() != 0) GTEST_SKIP() << "network namespaces need root";
    ASSERT_TRUE(ready_) << "could not make the namespace hosts";
    ::setenv("FLIGHTSIM_NETNS_PREFIX", prefix().c_str(), 1);  // for netns_agent.sh, through mpirun
  }

  static fs::path hosts_file(const fs::path& dir, const std::string& discovery = "unicast",
                             const std::string& file_system = "shared") {
    const fs::path file = dir / "hosts.yaml";
    std::ofstream(file) << "launcher: a\nnetwork: 198.51.100.0/24\nagent: " << (here / "netns_agent.sh").string()
                        << "\ndiscovery: " << discovery << "\nfile_system: " << file_system << "\nhosts:\n"
                           "  - {name: a, address: 198.51.100.1, ranks: 1, services: [recorder]}\n"
                           "  - {name: b, address: 198.51.100.2, ranks: 1}\n"
                           "  - {name: c, address: 198.51.100.3, services: [dynamics_svc, control_svc]}\n"
                           "  - {name: d, address: 198.51.100.4}\n";
    return file;
  }
  // `flightsim run` started inside host a's namespace.
  static testing::LauncherRun launch(const fs::path& out, const std::string& run_id, const fs::path& hosts,
                                     const std::vector<std::string>& extra = {}, const fs::path& file = scenario) {
    std::vector<std::string> argv{"ip", "netns", "exec", ns(1), bin + "/flightsim", "run", file.string(), "--out",
                                  out.string(), "--run-id", run_id, "--quiet", "--hosts", hosts.string(),
                                  "--set", "output.record=true"};
    argv.insert(argv.end(), extra.begin(), extra.end());
    return testing::start_process(argv, out.string() + ".launcher.txt");
  }

  // A test PKI (scripts/make_test_pki.sh) with a certificate for every participant of the runs
  // here; returns the script's output, ending in "exit 0" when it made them.
  static std::string make_pki(const fs::path& folder) {
    return testing::command_output((here.parent_path().parent_path() / "scripts" / "make_test_pki.sh").string() + " " +
                                   folder.string() + " flightsim recorder dynamics_svc control_svc solver_rank_0 solver_rank_1 2>&1");
  }

  static bool ready_;
};
bool MultiHost::ready_ = false;

// Discovery by every host a unicast peer of every other, or through Fast DDS's discovery server.
class MultiHostDiscovery : public MultiHost, public ::testing::WithParamInterface<std::string> {};
INSTANTIATE_TEST_SUITE_P(Discovery, MultiHostDiscovery, ::testing::Values("unicast", "server"));

TEST_P(MultiHostDiscovery, RanksSplitOverTwoHostsFlyTheSingleHostTrajectoryAndAnOutsideSubscriberSeesEveryStep) {
  const bool server = GetParam() == "server";
  const fs::path dir = testing::temp_folder("multi-host-" + GetParam());
  fs::create_directories(dir);
  const fs::path one = dir / "one_host";
  const auto single = testing::start_launcher(scenario, one, testing::unique_run_id("one-host"));
  ASSERT_EQ(testing::wait_launcher(single, 120s), 0) << read_file(single.output);

  // The outside subscriber on d: the run's profile (every host an initial peer) and its partition.
  const std::string run_id = testing::unique_run_id("multi");
  const fs::path profile = dir / "outside_profile.xml";
  std::ofstream(profile) << bus::multi_host_profile({"198.51.100.1", "198.51.100.2", "198.51.100.3", "198.51.100.4"},
                                                   server ? "198.51.100.1" : "");
  const auto outside = testing::start_process({"ip", "netns", "exec", ns(4), "env", "FLIGHTSIM_DDS_PROFILE=" + profile.string(),
                                               bin + "/recorder", "record", "--out", (dir / "outside.mcap").string(),
                                               "--domain", "0", "--partition", "run/" + run_id},
                                              dir / "outside.txt");
  const fs::path out = dir / "multi_host";
  const auto run = launch(out, run_id, hosts_file(dir, GetParam()), {"--set", "output.video=true"});
  const int code = testing::wait_launcher(run, 180s);
  std::this_thread::sleep_for(1s);
  kill(outside.pid, SIGINT);
  ASSERT_EQ(testing::wait_launcher(outside, 30s), 0) << read_file(outside.output);
  const std::string said = read_file(run.output);
  ASSERT_EQ(code, 0) << said;
  EXPECT_NE(said.find("dynamics_svc: c (198.51.100.3)"), std::string::npos) << said;
  EXPECT_NE(said.find("solver_ranks: a 1, b 1"), std::string::npos) << said;
  EXPECT_EQ(said.find("discovery server on 198.51.100.1:11811") != std::string::npos, server) << said;
  EXPECT_TRUE(read_file(out / "trajectory.csv") == read_file(one / "trajectory.csv"))
      << "the multi-host trajectory differs from the single-host one\n" << said;
  EXPECT_EQ(testing::line_count(out / "trajectory.csv"), 102u);
  EXPECT_NE(said.find("viewer_svc: a (198.51.100.1)"), std::string::npos) << said;
  EXPECT_GT(fs::file_size(out / "flight.mp4"), 1000u);
  EXPECT_EQ(testing::recorded_messages(out / "recording.mcap", "state"), 101);
  EXPECT_EQ(testing::recorded_messages(dir / "outside.mcap", "state"), 101) << read_file(outside.output);
  EXPECT_EQ(testing::recorded_messages(dir / "outside.mcap", "forces"), 200);
}

// DDS Security across the hosts: every participant with its certificate of the run's test PKI
// (the launcher hands the folder to the processes on other hosts through mpirun).
TEST_F(MultiHost, UnderDdsSecurityTheRunIsTheSameFlight) {
  const fs::path dir = testing::temp_folder("multi-host-secured");
  fs::create_directories(dir);
  const std::string made = make_pki(dir / "pki");
  ASSERT_NE(made.find("exit 0"), std::string::npos) << made;
  const fs::path one = dir / "one_host";
  const auto single = testing::start_launcher(scenario, one, testing::unique_run_id("one-host-plain"));
  ASSERT_EQ(testing::wait_launcher(single, 120s), 0) << read_file(single.output);
  const fs::path out = dir / "run";
  const auto run = launch(out, testing::unique_run_id("multi-secured"), hosts_file(dir),
                          {"--set", "bus.security=" + (dir / "pki").string()});
  ASSERT_EQ(testing::wait_launcher(run, 180s), 0) << read_file(run.output);
  EXPECT_TRUE(read_file(out / "trajectory.csv") == read_file(one / "trajectory.csv"));
  EXPECT_EQ(testing::recorded_messages(out / "recording.mcap", "state"), 101);
}

// Refused before any process starts anywhere (exit 2, no run folder): a host that does not
// answer through the agent, and more ranks on a host than it has cores.
TEST_F(MultiHost, AnUnreachableHostOrTooManyRanksForAHostAreRefusedBeforeAnythingStarts) {
  const fs::path dir = testing::temp_folder("multi-host-refused");
  fs::create_directories(dir);
  const auto refused = [&](const std::string& hosts_yaml, const std::vector<std::string>& extra) {
    std::ofstream(dir / "hosts.yaml") << "launcher: a\nnetwork: 198.51.100.0/24\nagent: "
                                      << (here / "netns_agent.sh").string() << "\nhosts:\n" << hosts_yaml;
    const fs::path out = dir / "run";
    const auto run = launch(out, testing::unique_run_id("refused"), dir / "hosts.yaml", extra);
    EXPECT_EQ(testing::wait_launcher(run, 60s), 2);
    EXPECT_FALSE(fs::exists(out));
    return read_file(run.output);
  };
  std::string said = refused("  - {name: a, address: 198.51.100.1, ranks: 1}\n  - {name: e, address: 198.51.100.9, ranks: 1}\n", {});
  EXPECT_NE(said.find("host e (198.51.100.9) cannot be reached through"), std::string::npos) << said;
  const unsigned cores = std::thread::hardware_concurrency();
  said = refused("  - {name: a, address: 198.51.100.1, ranks: 1}\n  - {name: b, address: 198.51.100.2, ranks: " +
                     std::to_string(cores + 1) + "}\n",
                 {"--set", "solver.ranks=" + std::to_string(cores + 2)});
  EXPECT_NE(said.find("host b (198.51.100.2): expected at most its " + std::to_string(cores) + " cores of ranks, found " +
                      std::to_string(cores + 1)),
            std::string::npos)
      << said;
}

TEST_F(MultiHost, AProcessKilledOnAHostIsReportedWithTheHostsName) {
  const fs::path dir = testing::temp_folder("multi-host-kill");
  fs::create_directories(dir);
  const std::string run_id = testing::unique_run_id("multi-kill");
  const fs::path out = dir / "run";
  const auto run = launch(out, run_id, hosts_file(dir), {"--set", "time.steps=5000"});
  const auto deadline = std::chrono::steady_clock::now() + 120s;
  while (testing::line_count(out / "trajectory.csv") < 300 && testing::launcher_running(run) &&
         std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(10ms);
  const auto netns_of = [](pid_t pid) {
    const std::string text = testing::command_output("ip netns identify " + std::to_string(pid));
    return text.substr(0, text.find('\n'));
  };
  // Each process in its host's namespace: the ranks on a and b, dynamics_svc on c.
  std::set<std::string> rank_hosts;
  for (const pid_t pid : testing::processes_with(run_id)) {
    const std::string cmdline = read_file("/proc/" + std::to_string(pid) + "/cmdline");
    if (fs::path(cmdline.substr(0, cmdline.find('\0'))).filename() == "solver_fixture") rank_hosts.insert(netns_of(pid));
  }
  EXPECT_EQ(rank_hosts, (std::set<std::string>{ns(1), ns(2)}));
  const pid_t victim = testing::find_run_process(run_id, "dynamics_svc");
  ASSERT_NE(victim, 0) << read_file(run.output);
  EXPECT_EQ(netns_of(victim), ns(3));
  ASSERT_EQ(kill(victim, SIGKILL), 0);
  EXPECT_EQ(testing::wait_launcher(run, 60s), 1);
  const std::string said = read_file(run.output);
  EXPECT_NE(said.find("dynamics_svc on host c (198.51.100.3)"), std::string::npos) << said;
  EXPECT_TRUE(testing::wait_gone(run_id, 10s).empty()) << said;
}

// Hosts without a shared file system: b and c each see a disk of their own at the test's
// folder (netns_agent.sh), so the run folder there, and the DDS Security folder, exist only as
// the launcher copies them. A closed-loop mission under DDS Security, with dynamics_svc on c killed
// at a random step: it rejoins from the rejoin point on c's disk, and the run folder on a holds
// every host's outputs and logs, the trajectory byte-identical to one host's flight.
class SeparateDisks : public MultiHost {
 protected:
  void SetUp() override {
    MultiHost::SetUp();
    if (IsSkipped() || HasFatalFailure()) return;
    dir_ = testing::temp_folder("multi-host-separate-" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    disks_ = dir_.string() + "-disks";
    fs::create_directories(dir_);
    ::setenv("FLIGHTSIM_NETNS_PRIVATE", dir_.c_str(), 1);
    ::setenv("FLIGHTSIM_NETNS_DISKS", disks_.c_str(), 1);
  }
  void TearDown() override {
    ::unsetenv("FLIGHTSIM_NETNS_PRIVATE");
    ::unsetenv("FLIGHTSIM_NETNS_DISKS");
  }
  // What host i (198.51.100.i) finds at `path` under the test's folder.
  fs::path on_disk(int i, const fs::path& path) const { return disks_ / std::to_string(i) / fs::relative(path, dir_); }

  fs::path dir_, disks_;
};

TEST_F(SeparateDisks, EveryHostGetsTheInputsAndGivesBackItsOutputsAndARejoinOnAnotherDiskWorks) {
  const fs::path mission = here / "restart_mission.yaml";
  const std::string made = make_pki(dir_ / "pki");
  ASSERT_NE(made.find("exit 0"), std::string::npos) << made;
  const fs::path one = dir_ / "one_host";
  const auto single = testing::start_launcher(mission, one, testing::unique_run_id("one-host-mission"));
  ASSERT_EQ(testing::wait_launcher(single, 120s), 0) << read_file(single.output);

  const std::string run_id = testing::unique_run_id("separate");
  const fs::path out = dir_ / "run";
  const auto run = launch(out, run_id, hosts_file(dir_, "unicast", "separate"),
                          {"--set", "bus.security=" + (dir_ / "pki").string(), "--restarts", "2"}, mission);
  // c's own copy of the trajectory, which dynamics_svc writes there.
  const std::size_t kill_after = 500 + static_cast<std::size_t>(getpid() % 2000);
  const auto deadline = std::chrono::steady_clock::now() + 120s;
  while (testing::line_count(on_disk(3, out / "trajectory.csv")) < kill_after && testing::launcher_running(run) &&
         std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(5ms);
  EXPECT_FALSE(fs::exists(out / "trajectory.csv")) << "a's run folder has the trajectory c writes while the run flies";
  EXPECT_TRUE(fs::exists(on_disk(2, dir_ / "pki" / "identities" / "solver_rank_1.pem"))) << "the PKI was not copied to b";
  EXPECT_TRUE(fs::exists(on_disk(3, out / "scenario.yaml")));
  const pid_t victim = testing::find_run_process(run_id, "dynamics_svc");
  ASSERT_NE(victim, 0) << read_file(run.output);
  ASSERT_EQ(kill(victim, SIGKILL), 0);
  const int code = testing::wait_launcher(run, 180s);
  const std::string said = read_file(run.output);
  ASSERT_EQ(code, 0) << said;
  EXPECT_NE(said.find("restart 1: dynamics_svc rejoined at step"), std::string::npos) << said;
  EXPECT_TRUE(read_file(out / "trajectory.csv") == read_file(one / "trajectory.csv"))
      << "the trajectory differs from the single-host one (killed after " << kill_after << " rows)\n" << said;
  EXPECT_TRUE(read_file(out / "control.csv") == read_file(one / "control.csv"));
  EXPECT_TRUE(fs::exists(out / "logs" / "solver_rank_1.log")) << "b's rank log did not come back";
  for (const char* log : {"dynamics_svc.log", "control_svc.log"})
    EXPECT_GT(testing::line_count(out / "logs" / log), 0u) << log << " did not come back from c";
  EXPECT_EQ(util::checkpoint_steps(util::checkpoint_root(out)).size(), 2u) << "the last two checkpoints are kept";
  EXPECT_TRUE(fs::exists(out / "plots" / "forces.png")) << "control_svc's plots did not come back from c";
  EXPECT_FALSE(fs::exists(on_disk(1, out))) << "host a is the launcher's: nothing is copied to it";
  EXPECT_EQ(testing::recorded_messages(out / "recording.mcap", "state"), 4001);
  EXPECT_NE(read_file(out / "summary.json").find("\"outcome\": \"completed\""), std::string::npos);
}

// `file_system: shared` (the default) where the hosts do not share the run folder is refused
// before anything starts, naming the host (exit 2, no run folder).
TEST_F(SeparateDisks, ASharedFileSystemThatIsNotThereIsRefusedBeforeAnythingStarts) {
  const fs::path out = dir_ / "run";
  const auto run = launch(out, testing::unique_run_id("unshared"), hosts_file(dir_));
  EXPECT_EQ(testing::wait_launcher(run, 60s), 2);
  const std::string said = read_file(run.output);
  EXPECT_NE(said.find("host b (198.51.100.2) does not see the run folder " + out.string()), std::string::npos) << said;
  EXPECT_NE(said.find("file_system: separate"), std::string::npos) << said;
  EXPECT_FALSE(fs::exists(out));
}

}  // namespace
}  // namespace flightsim
