// SPDX-License-Identifier: MIT
// ProcessGroup::start and wait_any: exit reporting, exec failure, what the child inherits.
#include "launcher_test_support.hpp"
#include "process_group.hpp"
#include "stop_signals.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/resource.h>
#include <unistd.h>

#include <stdexcept>

namespace flightsim::launcher {
namespace {

using namespace test;

TEST(ProcessStart, NormalExitCodeIsReported) {
  ScratchDir dir;
  ProcessGroup group;
  const auto t0 = Clock::now();
  const pid_t pid = group.start(sh_child("exits_7", "echo bye; exit 7", dir.path / "exits_7.log"));
  EXPECT_EQ(group.running(), 1u);
  const auto exit = group.wait_any(3s);
  ASSERT_TRUE(exit.has_value());
  EXPECT_LT(seconds_since(t0), 1.0);
  EXPECT_EQ(exit->name, "exits_7");
  EXPECT_EQ(exit->pid, pid);
  EXPECT_EQ(exit->exit_code, 7);
  EXPECT_EQ(exit->signal, 0);
  EXPECT_FALSE(exit->stopped_by_us);
  EXPECT_EQ(exit->last_log_lines, std::vector<std::string>{"bye"});
  EXPECT_EQ(group.running(), 0u);
  EXPECT_EQ(proc_state(pid), '\0') << "reaped, not a zombie";
  EXPECT_NE(describe(*exit).find("exits_7 (pid " + std::to_string(pid) + ") exited with code 7"),
            std::string::npos);
}

TEST(ProcessStart, KillNineIsReportedAsSignal9WithLastLogLines) {
  ScratchDir dir;
  const auto log = dir.path / "victim.log";
  ProcessGroup group;
  const pid_t pid =
      group.start(sh_child("victim", "echo first; echo second >&2; echo ready; exec sleep 1000", log));
  ASSERT_EQ(wait_for_lines(log, 3).size(), 3u);
  ASSERT_EQ(::kill(pid, SIGKILL), 0);
  const auto exit = group.wait_any(2s);
  ASSERT_TRUE(exit.has_value());
  EXPECT_EQ(exit->pid, pid);
  EXPECT_EQ(exit->signal, SIGKILL);
  EXPECT_EQ(exit->exit_code, -1);
  EXPECT_FALSE(exit->stopped_by_us);
  EXPECT_EQ(exit->last_log_lines, (std::vector<std::string>{"first", "second", "ready"}));
  const std::string text = describe(*exit);
  EXPECT_NE(text.find("victim (pid " + std::to_string(pid) + ") was killed by signal 9 (Killed)"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("\n    second"), std::string::npos) << text;
}

// mpirun placing one process on another host exits 128 + s when that process dies of signal s.
TEST(ProcessStart, ARelaysExitCodeOfASignalReadsAsThatSignalOnlyWhenItRelays) {
  ScratchDir dir;
  ProcessGroup group;
  ProcessSpec relay = sh_child("relay", "exit 137", dir.path / "relay.log");
  relay.relays_signals = true;
  group.start(relay);
  auto exit = group.wait_any(3s);
  ASSERT_TRUE(exit.has_value());
  EXPECT_EQ(exit->signal, SIGKILL);
  EXPECT_EQ(exit->exit_code, -1);
  group.start(sh_child("plain", "exit 137", dir.path / "plain.log"));
  exit = group.wait_any(3s);
  ASSERT_TRUE(exit.has_value());
  EXPECT_EQ(exit->signal, 0);
  EXPECT_EQ(exit->exit_code, 137);
  relay.name = "relay_error";
  relay.argv.back() = "exit 1";
  group.start(relay);
  exit = group.wait_any(3s);
  ASSERT_TRUE(exit.has_value());
  EXPECT_EQ(exit->signal, 0);
  EXPECT_EQ(exit->exit_code, 1);
}

TEST(ProcessStart, LastLogLinesKeepsTheLastTwenty) {
  ScratchDir dir;
  ProcessGroup group;
  group.start(sh_child("chatty", "i=1; while [ $i -le 30 ]; do echo \"line $i\"; i=$((i+1)); done",
                       dir.path / "chatty.log"));
  const auto exit = group.wait_any(3s);
  ASSERT_TRUE(exit.has_value());
  ASSERT_EQ(exit->last_log_lines.size(), 20u);
  EXPECT_EQ(exit->last_log_lines.front(), "line 11");
  EXPECT_EQ(exit->last_log_lines.back(), "line 30");
}

TEST(ProcessStart, WaitAnyTimesOutWithoutSpinning) {
  ScratchDir dir;
  ProcessGroup group;
  group.start(sh_child("sleeper", "exec sleep 1000", dir.path / "sleeper.log"));
  rusage before{};
  ::getrusage(RUSAGE_SELF, &before);
  const auto t0 = Clock::now();
  EXPECT_FALSE(group.wait_any(300ms).has_value());
  const double wall = seconds_since(t0);
  rusage after{};
  ::getrusage(RUSAGE_SELF, &after);
  const auto cpu_us = [](const rusage& r) {
    return (r.ru_utime.tv_sec + r.ru_stime.tv_sec) * 1'000'000.0 + r.ru_utime.tv_usec + r.ru_stime.tv_usec;
  };
  EXPECT_GE(wall, 0.3);
  EXPECT_LT(wall, 0.5);
  EXPECT_LT(cpu_us(after) - cpu_us(before), 30'000.0) << "CPU microseconds spent waiting";
  EXPECT_EQ(group.running_names(), std::vector<std::string>{"sleeper"});
}

TEST(ProcessStart, WaitAnyReturnsEarlyWhenWakeFdIsReadable) {
  ScratchDir dir;
  ProcessGroup group;
  group.start(sh_child("sleeper", "exec sleep 1000", dir.path / "sleeper.log"));
  int fds[2];
  ASSERT_EQ(::pipe(fds), 0);
  ASSERT_EQ(::write(fds[1], "x", 1), 1);
  const auto t0 = Clock::now();
  EXPECT_FALSE(group.wait_any(5s, fds[0]).has_value());
  EXPECT_LT(seconds_since(t0), 0.1);
  ::close(fds[0]);
  ::close(fds[1]);
}

TEST(ProcessStart, WaitAnyWithNothingRunningReturnsAtOnce) {
  ProcessGroup group;
  const auto t0 = Clock::now();
  EXPECT_FALSE(group.wait_any(5s).has_value());
  EXPECT_LT(seconds_since(t0), 0.05);
}

// Exec failure must be reported by start() itself, at once, naming what failed.
void expect_start_throws(ProcessGroup& group, const ProcessSpec& spec, const std::string& want1,
                         const std::string& want2) {
  const auto t0 = Clock::now();
  try {
    group.start(spec);
    ADD_FAILURE() << "start(" << spec.argv.front() << ") did not throw";
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(want1), std::string::npos) << what;
    EXPECT_NE(what.find(want2), std::string::npos) << what;
    EXPECT_NE(what.find(spec.name), std::string::npos) << what;
  }
  EXPECT_LT(seconds_since(t0), 0.5);
  EXPECT_EQ(group.running(), 0u);
  EXPECT_TRUE(children_of(::getpid()).empty()) << "the failed child was reaped";
}

TEST(ProcessStart, ExecFailureThrowsNamingTheProgram) {
  ScratchDir dir;
  ProcessGroup group;
  expect_start_throws(group, {"ghost", {"flightsim-no-such-program"}, dir.path / "a.log", {}},
                      "'flightsim-no-such-program' not found on PATH", "cannot start ghost");
  expect_start_throws(group, {"ghost2", {"/nonexistent/dir/prog", "-x"}, dir.path / "b.log", {}},
                      "/nonexistent/dir/prog", "No such file or directory");

  const auto not_executable = dir.path / "not_executable.sh";
  std::ofstream(not_executable) << "#!/bin/sh\necho hi\n";
  expect_start_throws(group, {"noexec", {not_executable.string()}, dir.path / "c.log", {}},
                      not_executable.string(), "Permission denied");

  const auto garbage = dir.path / "garbage.bin";
  std::ofstream(garbage) << "this is not a program\n";
  std::filesystem::permissions(garbage, std::filesystem::perms::owner_all);
  expect_start_throws(group, {"garbage", {garbage.string()}, dir.path / "d.log", {}},
                      garbage.string(), "Exec format error");

  expect_start_throws(group, {"nolog", {"/bin/true"}, "/proc/flightsim/x.log", {}},
                      "cannot open log file /proc/flightsim/x.log", "nolog");
}

TEST(ProcessStart, EnvAdditionsAndOverridesReachTheChild) {
  ScratchDir dir;
  const auto log = dir.path / "env.log";
  ::setenv("FLIGHTSIM_TEST_INHERITED", "inherited", 1);
  ::setenv("FLIGHTSIM_TEST_OVERRIDDEN", "old", 1);
  ProcessGroup group;
  ProcessSpec spec = sh_child(
      "env", "echo \"$FLIGHTSIM_TEST_ADDED|$FLIGHTSIM_TEST_OVERRIDDEN|$FLIGHTSIM_TEST_INHERITED\"; "
             "env | grep -c '^FLIGHTSIM_TEST_OVERRIDDEN='", log);
  spec.env = {{"FLIGHTSIM_TEST_ADDED", "a b=c"}, {"FLIGHTSIM_TEST_OVERRIDDEN", "new"}};
  group.start(spec);
  const auto exit = group.wait_any(3s);
  ASSERT_TRUE(exit.has_value());
  EXPECT_EQ(exit->exit_code, 0);
  EXPECT_EQ(read_lines(log), (std::vector<std::string>{"a b=c|new|inherited", "1"}));
}

TEST(ProcessStart, ProgramIsLookedUpOnTheChildsPath) {
  ScratchDir dir;
  const auto tool = dir.path / "flightsim_fake_tool";
  std::ofstream(tool) << "#!/bin/sh\necho \"fake tool $1\"\n";
  std::filesystem::permissions(tool, std::filesystem::perms::owner_all);
  ProcessGroup group;
  group.start({"tool", {"flightsim_fake_tool", "arg"}, dir.path / "tool.log",
               {{"PATH", dir.path.string() + ":/usr/bin:/bin"}}});
  const auto exit = group.wait_any(3s);
  ASSERT_TRUE(exit.has_value());
  EXPECT_EQ(exit->exit_code, 0);
  EXPECT_EQ(exit->last_log_lines, std::vector<std::string>{"fake tool arg"});
}

TEST(ProcessStart, LogReceivesStdoutAndStderrAndIsTruncated) {
  ScratchDir dir;
  const auto log = dir.path / "sub" / "both.log";
  std::filesystem::create_directories(log.parent_path());
  std::ofstream(log) << "stale 1\nstale 2\nstale 3\n";
  ProcessGroup group;
  group.start(sh_child("both", "echo out1; echo err1 >&2; echo out2; echo err2 >&2", log));
  ASSERT_TRUE(group.wait_any(3s).has_value());
  EXPECT_EQ(read_lines(log), (std::vector<std::string>{"out1", "err1", "out2", "err2"}));
}

TEST(ProcessStart, LogFolderIsCreated) {
  ScratchDir dir;
  const auto log = dir.path / "run" / "logs" / "x.log";
  ProcessGroup group;
  group.start(sh_child("x", "echo made", log));
  ASSERT_TRUE(group.wait_any(3s).has_value());
  EXPECT_EQ(read_lines(log), std::vector<std::string>{"made"});
}

TEST(ProcessStart, StdinIsDevNull) {
  ScratchDir dir;
  const auto log = dir.path / "stdin.log";
  ProcessGroup group;
  group.start(sh_child("stdin", "readlink /proc/self/fd/0; cat; echo \"cat rc=$?\"", log));
  const auto exit = group.wait_any(3s);  // `cat` would hang on an inherited terminal or pipe
  ASSERT_TRUE(exit.has_value());
  EXPECT_EQ(read_lines(log), (std::vector<std::string>{"/dev/null", "cat rc=0"}));
}

TEST(ProcessStart, ChildLeadsItsOwnProcessGroup) {
  ScratchDir dir;
  ProcessGroup group;
  const pid_t pid = group.start(sh_child("leader", "exec sleep 1000", dir.path / "leader.log"));
  EXPECT_EQ(::getpgid(pid), pid);
  EXPECT_NE(::getpgid(pid), ::getpgrp());
}

TEST(ProcessStart, ChildDoesNotInheritSignalMaskOrIgnoredSignals) {
  ScratchDir dir;
  const auto log = dir.path / "mask.log";
  StopSignals stop;  // blocks SIGINT and SIGTERM in this thread
  struct sigaction ignore{};
  struct sigaction old{};
  ignore.sa_handler = SIG_IGN;
  ::sigaction(SIGPIPE, &ignore, &old);
  ProcessGroup group;
  group.start(sh_child("mask", "exec grep -E '^Sig(Blk|Ign)' /proc/self/status", log));
  ::sigaction(SIGPIPE, &old, nullptr);
  ASSERT_TRUE(group.wait_any(3s).has_value());
  EXPECT_EQ(read_lines(log),
            (std::vector<std::string>{"SigBlk:\t0000000000000000", "SigIgn:\t0000000000000000"}));
}

TEST(ProcessStart, NoDescriptorLeaksIntoChildren) {
  ScratchDir dir;
  ProcessGroup group;
  group.start(sh_child("first", "exec sleep 1000", dir.path / "first.log"));
  const int leaky = ::open("/dev/zero", O_RDONLY);  // deliberately without O_CLOEXEC
  ASSERT_GE(leaky, 0);
  const auto log = dir.path / "second.log";
  group.start(sh_child("second", "exec ls -l /proc/self/fd", log));
  ::close(leaky);
  const auto exit = group.wait_any(3s);
  ASSERT_TRUE(exit.has_value());
  EXPECT_EQ(exit->name, "second");
  int fd_entries = 0;
  for (const auto& line : read_lines(log)) {
    if (line.find(" -> ") == std::string::npos) continue;
    ++fd_entries;
    EXPECT_EQ(line.find("first.log"), std::string::npos) << line;
    EXPECT_EQ(line.find("/dev/zero"), std::string::npos) << line;
    EXPECT_EQ(line.find("pipe:"), std::string::npos) << line;
  }
  EXPECT_EQ(fd_entries, 4) << "0, 1, 2 and the directory ls itself reads";
}

}  // namespace
}  // namespace flightsim::launcher
