// SPDX-License-Identifier: MIT
// Supervisor of the run's child processes. Each child leads its own process group, so that
// everything it spawns (mpirun and its ranks) is signalled with it; each child gets
// PR_SET_PDEATHSIG(SIGTERM), so a launcher killed with SIGKILL does not leave it behind.
// Not thread-safe: use one ProcessGroup from one thread (the launcher's main loop). The
// death signal is tied to the thread that calls start(), so that thread must outlive the
// children (the main thread does).
#pragma once

#include <csignal>

#include "process_spec.hpp"

#include <sys/types.h>

#include <chrono>
#include <cstddef>
#include <deque>
#include <optional>
#include <string>
#include <vector>

namespace flightsim::launcher {

class ProcessGroup {
 public:
  // stop_signal: what stop_all() sends first (a run's processes: SIGUSR1, util/stop_flag.hpp).
  explicit ProcessGroup(std::chrono::milliseconds grace = std::chrono::seconds(3), int stop_signal = SIGTERM);
  ~ProcessGroup();  // stop_all()
  ProcessGroup(const ProcessGroup&) = delete;
  ProcessGroup& operator=(const ProcessGroup&) = delete;
  ProcessGroup(ProcessGroup&&) = delete;
  ProcessGroup& operator=(ProcessGroup&&) = delete;

  // Starts the child and returns its pid once exec has succeeded. Throws std::runtime_error
  // naming the process and program when it cannot be found, opened or executed.
  pid_t start(const ProcessSpec& spec);

  // The next child to end (reaped), or nullopt after `timeout`. Sleeps in poll() on pidfds
  // (or polls waitpid every 10 ms on kernels without them); never spins. Returns nullopt at
  // once when nothing is running.
  std::optional<ProcessExit> wait_any(std::chrono::milliseconds timeout);
  // Same, but also returns nullopt as soon as `wake_fd` is readable (e.g. StopSignals::fd()).
  std::optional<ProcessExit> wait_any(std::chrono::milliseconds timeout, int wake_fd);

  // The stop signal to each child's whole process group (and to groups whose leader already
  // ended but whose members live on), waits up to the grace time, then SIGKILL; reaps every child.
  // Returns the exits not yet returned by wait_any, in the order they were reaped.
  std::vector<ProcessExit> stop_all();

  [[nodiscard]] std::size_t running() const;
  [[nodiscard]] std::vector<std::string> running_names() const;

 private:
  struct Child {
    std::string name;
    std::string host;
    pid_t pid = 0;
    int pidfd = -1;  // -1 where the kernel has no pidfd_open
    std::filesystem::path log_file;
    bool signalled = false;
    bool relays_signals = false;  // ProcessSpec::relays_signals
  };

  void reap(pid_t which);  // waitpid(which, WNOHANG) until nothing more; fills exited_
  void reap_all();
  void sleep_until_event(std::chrono::milliseconds timeout, int wake_fd) const;
  void signal_everything(int sig);
  [[nodiscard]] bool any_group_alive() const;

  std::chrono::milliseconds grace_;
  int stop_signal_;
  std::vector<Child> children_;     // running, not yet reaped
  std::vector<pid_t> groups_;       // process groups we created whose members may live on
  std::deque<ProcessExit> exited_;  // reaped, not yet returned
};

}  // namespace flightsim::launcher
