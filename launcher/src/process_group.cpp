// SPDX-License-Identifier: MIT
#include "process_group.hpp"

#include "log_tail.hpp"
#include "process_probe.hpp"
#include "spawn.hpp"

#include <poll.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>

namespace flightsim::launcher {
namespace {

using Clock = std::chrono::steady_clock;

// Without pidfds (kernels < 5.3) exits are noticed by polling waitpid at this period.
constexpr std::chrono::milliseconds fallback_poll{10};
// Process groups whose leader is gone have no pidfd; stop_all looks at them at this period.
constexpr std::chrono::milliseconds group_poll{20};
// After SIGKILL, members reparented to init still take a moment to die.
constexpr std::chrono::milliseconds kill_settle{1000};

int ceil_ms(Clock::duration d) {
  const auto ms = std::chrono::ceil<std::chrono::milliseconds>(d).count();
  return static_cast<int>(std::clamp<decltype(ms)>(ms, 0, 1'000'000));
}

bool group_exists(pid_t pgid) { return ::kill(-pgid, 0) == 0 || errno != ESRCH; }

}  // namespace

ProcessGroup::ProcessGroup(std::chrono::milliseconds grace, int stop_signal) : grace_(grace), stop_signal_(stop_signal) {}

ProcessGroup::~ProcessGroup() {
  try {
    stop_all();
  } catch (...) {  // a destructor must not throw; stop_all only allocates
  }
}

pid_t ProcessGroup::start(const ProcessSpec& spec) {
  const SpawnedChild c = spawn_child(spec);
  children_.push_back(Child{spec.name, spec.host, c.pid, c.pidfd, spec.log_file, false, spec.relays_signals});
  groups_.push_back(c.pid);  // the child leads its own group: pgid == pid
  return c.pid;
}

void ProcessGroup::reap(pid_t which) {
  for (;;) {
    int status = 0;
    struct rusage usage {};
    const pid_t pid = ::wait4(which, &status, WNOHANG, &usage);
    if (pid < 0 && errno == EINTR) continue;
    if (pid <= 0) return;  // 0: none ended; ECHILD: none of ours there
    const auto it = std::find_if(children_.begin(), children_.end(),
                                 [pid](const Child& c) { return c.pid == pid; });
    if (it == children_.end()) continue;  // an orphaned group member (we are its subreaper)
    ProcessExit e;
    e.name = it->name;
    e.host = it->host;
    e.pid = pid;
    e.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    e.signal = WIFSIGNALED(status) ? WTERMSIG(status) : 0;
    if (it->relays_signals && e.exit_code > 128 && e.exit_code < 128 + 65) {  // the relayed child's signal
      e.signal = e.exit_code - 128;
      e.exit_code = -1;
    }
    e.stopped_by_us = it->signalled;
    e.cpu_s = static_cast<double>(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) +
              1e-6 * static_cast<double>(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
    e.log_file = it->log_file;
    if (!it->log_file.empty()) e.last_log_lines = tail_lines(it->log_file, exit_log_lines);
    if (it->pidfd >= 0) ::close(it->pidfd);
    children_.erase(it);
    exited_.push_back(std::move(e));
  }
}

void ProcessGroup::reap_all() {
  std::vector<pid_t> pids;
  for (const auto& c : children_) pids.push_back(c.pid);
  for (const pid_t pid : pids) reap(pid);
  // Members of our groups that were reparented to us (only if we are a child subreaper).
  for (const pid_t g : groups_) reap(-g);
  // Forget groups that are truly empty: from then on their number may be reused, and a
  // later kill(-g) must not hit somebody else's group. (Zombie members keep it reserved.)
  std::erase_if(groups_, [this](pid_t g) {
    const bool leader_running = std::any_of(children_.begin(), children_.end(),
                                            [g](const Child& c) { return c.pid == g; });
    return !leader_running && !group_exists(g);
  });
}

void ProcessGroup::sleep_until_event(std::chrono::milliseconds timeout, int wake_fd) const {
  std::vector<pollfd> fds;
  bool all_have_pidfd = true;
  for (const auto& c : children_) {
    if (c.pidfd >= 0) fds.push_back(pollfd{c.pidfd, POLLIN, 0});
    else all_have_pidfd = false;
  }
  if (wake_fd >= 0) fds.push_back(pollfd{wake_fd, POLLIN, 0});
  if (!all_have_pidfd) timeout = std::min(timeout, fallback_poll);
  ::poll(fds.data(), fds.size(), ceil_ms(timeout));  // EINTR: the caller re-checks anyway
}

std::optional<ProcessExit> ProcessGroup::wait_any(std::chrono::milliseconds timeout) {
  return wait_any(timeout, -1);
}

std::optional<ProcessExit> ProcessGroup::wait_any(std::chrono::milliseconds timeout, int wake_fd) {
  const auto deadline = Clock::now() + timeout;
  for (;;) {
    reap_all();
    if (!exited_.empty()) {
      ProcessExit e = std::move(exited_.front());
      exited_.pop_front();
      return e;
    }
    if (children_.empty()) return std::nullopt;
    if (wake_fd >= 0) {
      pollfd p{wake_fd, POLLIN, 0};
      if (::poll(&p, 1, 0) > 0) return std::nullopt;
    }
    const auto now = Clock::now();
    if (now >= deadline) return std::nullopt;
    sleep_until_event(std::chrono::ceil<std::chrono::milliseconds>(deadline - now), wake_fd);
  }
}

bool ProcessGroup::any_group_alive() const {
  return std::any_of(groups_.begin(), groups_.end(),
                     [](pid_t g) { return !live_group_members(g).empty(); });
}

void ProcessGroup::signal_everything(int sig) {
  for (auto& c : children_) {
    c.signalled = true;
    if (::kill(-c.pid, sig) != 0) ::kill(c.pid, sig);
  }
  for (const pid_t g : groups_) {
    const bool leader_running = std::any_of(children_.begin(), children_.end(),
                                            [g](const Child& c) { return c.pid == g; });
    if (!leader_running && !live_group_members(g).empty()) ::kill(-g, sig);
  }
}

std::vector<ProcessExit> ProcessGroup::stop_all() {
  std::vector<ProcessExit> out;
  const auto drain = [&] {
    for (; !exited_.empty(); exited_.pop_front()) out.push_back(std::move(exited_.front()));
  };
  const auto all_gone = [&] { return children_.empty() && !any_group_alive(); };

  reap_all();
  drain();  // these ended on their own: stopped_by_us stays false
  if (!all_gone()) {
    signal_everything(stop_signal_);
    const auto deadline = Clock::now() + grace_;
    for (;;) {
      reap_all();
      drain();
      if (all_gone()) break;
      const auto now = Clock::now();
      if (now >= deadline) break;
      sleep_until_event(std::min(group_poll, std::chrono::ceil<std::chrono::milliseconds>(deadline - now)), -1);
    }
  }
  if (!all_gone()) {
    signal_everything(SIGKILL);
    std::vector<pid_t> pids;
    for (const auto& c : children_) pids.push_back(c.pid);
    for (const pid_t pid : pids) {
      siginfo_t info{};
      // Block until the leader is a zombie, then reap it through the common path.
      while (::waitid(P_PID, static_cast<id_t>(pid), &info, WEXITED | WNOWAIT) != 0 && errno == EINTR) {
      }
      reap(pid);
    }
    drain();
    const auto settle = Clock::now() + kill_settle;
    while (any_group_alive() && Clock::now() < settle) {
      reap_all();
      ::poll(nullptr, 0, 5);
    }
  }
  reap_all();
  drain();
  std::erase_if(groups_, [](pid_t g) { return live_group_members(g).empty(); });
  return out;
}

std::size_t ProcessGroup::running() const { return children_.size(); }

std::vector<std::string> ProcessGroup::running_names() const {
  std::vector<std::string> names;
  for (const auto& c : children_) names.push_back(c.name);
  return names;
}

}  // namespace flightsim::launcher
