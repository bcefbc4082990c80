// SPDX-License-Identifier: MIT
#include "util/stop_flag.hpp"

#include <atomic>
#include <csignal>
#include <mutex>
#include <thread>

#include <pthread.h>

namespace flightsim::util {
namespace {
using Clock = std::chrono::steady_clock;
std::atomic<int> g_stop_signal{0};
std::atomic<bool> g_now{false};
std::atomic<Clock::rep> g_first_signal{0};
std::atomic<std::chrono::milliseconds::rep> g_grace_ms{-1};  // -1: no checkpointed stop first

sigset_t stop_set() {
  sigset_t set;
  sigemptyset(&set);
  for (const int sig : {SIGINT, SIGTERM, SIGHUP, SIGUSR1}) sigaddset(&set, sig);
  return set;
}

void note(int sig) {
  const auto now = Clock::now();
  if (g_stop_signal.load() == 0) {
    g_first_signal.store(now.time_since_epoch().count());
  } else if (now - Clock::time_point{Clock::duration(g_first_signal.load())} >= std::chrono::seconds(1)) {
    g_now.store(true);  // a second signal, not the same one passed on
  }
  if (sig == SIGUSR1) g_now.store(true);
  g_stop_signal.store(sig);
}
}  // namespace

void block_stop_signals() {
  static std::once_flag once;
  std::call_once(once, [] {
    const sigset_t set = stop_set();
    pthread_sigmask(SIG_BLOCK, &set, nullptr);
    std::thread([set] {
      for (int sig = 0; sigwait(&set, &sig) == 0;) note(sig);
    }).detach();
  });
}

bool stop_requested() noexcept { return g_stop_signal.load() != 0; }

int stop_signal() noexcept { return g_stop_signal.load(); }

void stop_with_checkpoint_first(std::chrono::milliseconds grace) noexcept { g_grace_ms.store(grace.count()); }

bool stop_now() noexcept {
  if (g_stop_signal.load() == 0) return false;
  const auto grace = g_grace_ms.load();
  if (grace < 0 || g_now.load()) return true;
  const Clock::time_point first{Clock::duration(g_first_signal.load())};
  return Clock::now() - first > std::chrono::milliseconds(grace);
}

}  // namespace flightsim::util
