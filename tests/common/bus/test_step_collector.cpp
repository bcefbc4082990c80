// SPDX-License-Identifier: MIT
// "Wait for the message of step n from these peers": real DDS participants in one process.
#include <gtest/gtest.h>

#include <unistd.h>

#include <atomic>
#include <thread>

#include "bus/heartbeat.hpp"
#include "bus/step_collector.hpp"
#include "bus/writer.hpp"

namespace flightsim::bus {
namespace {
using namespace std::chrono_literals;

std::string run_id(const char* name) { return std::string(name) + "-" + std::to_string(getpid()); }

msg::Forces forces(std::int64_t step, int rank) {
  msg::Forces f;
  f.step(step);
  f.rank(rank);
  f.rank_count(2);
  return f;
}

struct Pair {
  explicit Pair(const std::string& id)
      : sender({0, id, "sender"}), receiver({0, id, "receiver"}), writer(sender),
        collector(receiver, {"solver_rank_0", "solver_rank_1"},
                  [](const msg::Forces& f) { return static_cast<std::size_t>(f.rank()); }) {}
  Participant sender, receiver;
  Writer<msg::Forces> writer;
  StepCollector<msg::Forces> collector;
};

TEST(StepCollector, ReturnsOneMessagePerPeerInPeerOrder) {
  Pair p(run_id("order"));
  p.writer.write(forces(0, 1));
  p.writer.write(forces(0, 0));
  const auto got = p.collector.wait(0, 10s);
  ASSERT_EQ(got.size(), 2u);
  EXPECT_EQ(got[0].rank(), 0);
  EXPECT_EQ(got[1].rank(), 1);
}

TEST(StepCollector, KeepsLaterStepsForLater) {
  Pair p(run_id("later"));
  p.writer.write(forces(1, 0));
  p.writer.write(forces(1, 1));
  p.writer.write(forces(0, 0));
  p.writer.write(forces(0, 1));
  EXPECT_EQ(p.collector.wait(0, 10s).size(), 2u);
  EXPECT_EQ(p.collector.wait(1, 1s).front().step(), 1);
}

TEST(StepCollector, TimeoutNamesTheMissingPeer) {
  Pair p(run_id("missing"));
  p.writer.write(forces(0, 0));
  const auto started = std::chrono::steady_clock::now();
  try {
    (void)p.collector.wait(0, 1500ms);
    FAIL() << "expected PeerTimeout";
  } catch (const PeerTimeout& e) {
    const double waited = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    EXPECT_GE(waited, 1.5);
    EXPECT_LT(waited, 2.5);
    ASSERT_EQ(e.missing().size(), 1u);
    EXPECT_EQ(e.missing()[0], "solver_rank_1");
    EXPECT_EQ(std::string(e.what()),
              "timed out after 1.5 s waiting for forces of step 0 from solver_rank_1 (have: solver_rank_0)");
  }
}

// A peer in the middle of a long step says "computing" (status topic): the wait goes on past
// its timeout, and ends when the messages come (a resolved-rotor solver's substeps).
TEST(StepCollector, AComputingPeerIsWaitedForPastTheTimeout) {
  Pair p(run_id("computing"));
  Heartbeat heartbeat(p.sender);
  std::thread peer([&] {
    for (int k = 0; k < 30; ++k) {  // 3 s of substeps, 6 times the timeout
      heartbeat.beat("computing", 0, "substep " + std::to_string(k));
      std::this_thread::sleep_for(100ms);
    }
    p.writer.write(forces(0, 0));
    p.writer.write(forces(0, 1));
  });
  const auto started = std::chrono::steady_clock::now();
  std::vector<msg::Forces> got;
  EXPECT_NO_THROW(got = p.collector.wait(0, 500ms));
  peer.join();
  EXPECT_EQ(got.size(), 2u);
  EXPECT_GT(std::chrono::steady_clock::now() - started, 2500ms);
}

// Other states ("running", as a viewer beats while it draws) do not hold a wait open.
TEST(StepCollector, OnlyComputingHoldsTheWaitOpen) {
  Pair p(run_id("running"));
  Heartbeat heartbeat(p.sender);
  std::atomic<bool> stop{false};
  std::thread peer([&] {
    while (!stop) {
      heartbeat.beat("running", 0);
      std::this_thread::sleep_for(50ms);
    }
  });
  const auto started = std::chrono::steady_clock::now();
  EXPECT_THROW((void)p.collector.wait(0, 500ms), PeerTimeout);
  const auto waited = std::chrono::steady_clock::now() - started;
  stop = true;
  peer.join();
  EXPECT_LT(waited, 1500ms);
}

TEST(StepCollector, TwoDifferentMessagesOfAStepFromOnePeerAreAProtocolError) {
  Pair p(run_id("twice"));
  msg::Forces other = forces(0, 0);
  other.time_s(1.0);
  p.writer.write(forces(0, 0));
  p.writer.write(other);
  EXPECT_THROW((void)p.collector.wait(0, 5s), ProtocolError);
}

TEST(StepCollector, TheSameMessageAgainIsTakenOnce) {
  // A service that rejoined the run sends its last message again (DESIGN §2).
  Pair p(run_id("again"));
  p.writer.write(forces(0, 0));
  p.writer.write(forces(0, 0));
  p.writer.write(forces(0, 1));
  EXPECT_EQ(p.collector.wait(0, 5s).size(), 2u);
}

TEST(StepCollector, LateJoinerReceivesHistory) {
  // A reader created after the writer has written (a restarted service) still gets the
  // samples the writer holds (transient-local).
  const std::string id = run_id("late");
  Participant sender({0, id, "sender"});
  Writer<msg::Forces> writer(sender);
  writer.write(forces(0, 0));
  writer.write(forces(0, 1));
  Participant receiver({0, id, "receiver"});
  StepCollector<msg::Forces> collector(receiver, {"solver_rank_0", "solver_rank_1"},
                                       [](const msg::Forces& f) { return static_cast<std::size_t>(f.rank()); });
  EXPECT_EQ(collector.wait(0, 10s).size(), 2u);
}

TEST(StepCollector, RunsDoNotMix) {
  // Same domain, other partition: nothing arrives.
  Participant sender({0, run_id("run-a"), "sender"});
  Participant receiver({0, run_id("run-b"), "receiver"});
  Writer<msg::Forces> writer(sender);
  StepCollector<msg::Forces> collector(receiver, {"solver_rank_0"}, [](const msg::Forces&) { return 0u; });
  writer.write(forces(0, 0));
  EXPECT_THROW((void)collector.wait(0, 1s), PeerTimeout);
}

}  // namespace
}  // namespace flightsim::bus
