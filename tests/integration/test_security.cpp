// SPDX-License-Identifier: MIT
// DDS Security on a run (issue 21): with bus.security naming a test PKI
// (scripts/make_test_pki.sh), every participant authenticates with its own certificate and
// every topic is encrypted. An outside reader without a certificate, or with one of another
// CA, discovers and records nothing of the run; a permitted one (its own certificate of the
// run's CA) records every step; the flight is the unsecured flight, byte for byte.
#include <gtest/gtest.h>

#include <signal.h>

#include <regex>
#include <thread>

#include "run_helpers.hpp"

namespace flightsim {
namespace {
namespace fs = std::filesystem;
using namespace std::chrono_literals;
using testing::read_file;

const std::string bin = FLIGHTSIM_BIN_DIR;
const fs::path source = FLIGHTSIM_SOURCE_DIR;
const fs::path scenario = source / "tests" / "integration" / "loop_100.yaml";

std::string make_pki(const fs::path& dir, const std::string& names) {
  return testing::command_output((source / "scripts" / "make_test_pki.sh").string() + " " + dir.string() + " " + names + " 2>&1");
}

TEST(DdsSecurity, OnlyAPermittedReaderSeesTheRunAndTheFlightIsUnchanged) {
  const fs::path dir = testing::temp_folder("dds-security");
  fs::create_directories(dir);
  const std::string made = make_pki(dir / "pki", "flightsim recorder dynamics_svc control_svc solver_rank_0 solver_rank_1 outside");
  ASSERT_NE(made.find("exit 0"), std::string::npos) << made;
  ASSERT_NE(make_pki(dir / "rogue", "outside").find("exit 0"), std::string::npos);  // another CA, same name

  const fs::path plain = dir / "plain";
  const auto unsecured = testing::start_launcher(scenario, plain, testing::unique_run_id("plain"));
  ASSERT_EQ(testing::wait_launcher(unsecured, 120s), 0) << read_file(unsecured.output);

  const std::string run_id = testing::unique_run_id("secured");
  const auto reader = [&](const std::string& name, const std::string& env) {
    return testing::start_process({"env", env, bin + "/recorder", "record", "--out", (dir / (name + ".mcap")).string(),
                                   "--domain", "0", "--partition", "run/" + run_id},
                                  dir / (name + ".txt"));
  };
  ::setenv("FLIGHTSIM_DDS_IDENTITY", "outside", 1);  // the outside readers' name (inherited by the readers)
  const auto permitted_as_outside = reader("outside", "FLIGHTSIM_DDS_SECURITY=" + (dir / "pki").string());
  const auto no_certificate = reader("no_certificate", "FLIGHTSIM_DDS_SECURITY=");
  const auto other_ca = reader("other_ca", "FLIGHTSIM_DDS_SECURITY=" + (dir / "rogue").string());
  ::unsetenv("FLIGHTSIM_DDS_IDENTITY");
  std::this_thread::sleep_for(2s);  // the readers are there before the run's first step

  const fs::path out = dir / "secured";
  const auto secured = testing::start_launcher(scenario, out, run_id,
                                               {"--set", "bus.security=" + (dir / "pki").string(), "--set", "output.record=true"});
  ASSERT_EQ(testing::wait_launcher(secured, 120s), 0) << read_file(secured.output);
  std::this_thread::sleep_for(1s);
  for (const auto* r : {&permitted_as_outside, &no_certificate, &other_ca}) {
    kill(r->pid, SIGINT);
    EXPECT_EQ(testing::wait_launcher(*r, 30s), 0) << read_file(r->output);
  }
  EXPECT_TRUE(read_file(out / "trajectory.csv") == read_file(plain / "trajectory.csv"));
  EXPECT_EQ(testing::recorded_messages(out / "recording.mcap", "state"), 101);
  EXPECT_EQ(testing::recorded_messages(dir / "outside.mcap", "state"), 101) << read_file(permitted_as_outside.output);
  EXPECT_EQ(testing::recorded_messages(dir / "outside.mcap", "forces"), 200);
  EXPECT_EQ(testing::recorded_messages(dir / "no_certificate.mcap", "state"), 0);
  EXPECT_EQ(testing::recorded_messages(dir / "no_certificate.mcap", "forces"), 0);
  EXPECT_EQ(testing::recorded_messages(dir / "other_ca.mcap", "state"), 0) << read_file(other_ca.output);
  EXPECT_EQ(testing::recorded_messages(dir / "other_ca.mcap", "forces"), 0);
}

TEST(DdsSecurity, AFolderWithoutTheSignedDocumentsOrAnIdentityIsRefusedBeforeAnythingStarts) {
  const fs::path dir = testing::temp_folder("dds-security-bad");
  fs::create_directories(dir / "pki");
  const std::string said = testing::command_output(bin + "/flightsim run " + scenario.string() + " --out " +
                                                   (dir / "run").string() + " --set bus.security=" + (dir / "pki").string() +
                                                   " --quiet 2>&1");
  EXPECT_NE(said.find("bus.security"), std::string::npos) << said;
  EXPECT_NE(said.find("no " + (dir / "pki" / "ca.pem").string()), std::string::npos) << said;
  EXPECT_NE(said.find("exit 2"), std::string::npos) << said;
  EXPECT_FALSE(fs::exists(dir / "run"));
  // A participant of the run without its certificate: named before anything starts.
  ASSERT_NE(make_pki(dir / "partial", "flightsim dynamics_svc control_svc solver_rank_0").find("exit 0"), std::string::npos);
  const std::string partial = testing::command_output(bin + "/flightsim run " + scenario.string() + " --out " +
                                                      (dir / "run").string() + " --set bus.security=" +
                                                      (dir / "partial").string() + " --quiet 2>&1");
  EXPECT_NE(partial.find("no readable " + (dir / "partial" / "identities" / "solver_rank_1.pem").string()), std::string::npos)
      << partial;
  EXPECT_NE(partial.find("exit 2"), std::string::npos) << partial;
  EXPECT_FALSE(fs::exists(dir / "run"));
}

}  // namespace
}  // namespace flightsim
