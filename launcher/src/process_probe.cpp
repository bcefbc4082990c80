// SPDX-License-Identifier: MIT
#include "process_probe.hpp"

#include <signal.h>

#include <cerrno>
#include <charconv>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <iterator>
#include <system_error>

#include <unistd.h>

namespace flightsim::launcher {
namespace {

struct StatFields {
  char state = '?';
  pid_t pgrp = 0;
};

// /proc/<pid>/stat is "pid (comm) S ppid pgrp ..."; comm may hold spaces and ')', so the
// fields are counted from the last ')'.
std::optional<StatFields> read_stat(pid_t pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/stat");
  std::string line;
  if (!in || !std::getline(in, line)) return std::nullopt;
  const auto close = line.rfind(')');
  if (close == std::string::npos || close + 4 >= line.size()) return std::nullopt;
  StatFields f;
  f.state = line[close + 2];
  long ppid = 0;
  long pgrp = 0;
  const char* p = line.data() + close + 4;  // ") S ppid": skip ')', ' ', state, ' '
  const char* end = line.data() + line.size();
  auto r = std::from_chars(p, end, ppid);
  if (r.ec != std::errc{} || r.ptr == end) return std::nullopt;
  r = std::from_chars(r.ptr + 1, end, pgrp);
  if (r.ec != std::errc{}) return std::nullopt;
  f.pgrp = static_cast<pid_t>(pgrp);
  return f;
}

bool runs(char state) { return state != 'Z' && state != 'X' && state != 'x'; }

}  // namespace

bool process_alive(pid_t pid) {
  if (pid <= 0) return false;
  const auto f = read_stat(pid);
  return f && runs(f->state);
}

std::vector<pid_t> live_group_members(pid_t pgid) {
  std::vector<pid_t> members;
  if (pgid <= 0) return members;
  if (::kill(-pgid, 0) != 0 && errno == ESRCH) return members;  // fast path: group is gone
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator("/proc", ec)) {
    const std::string name = entry.path().filename().string();
    long pid = 0;
    const auto r = std::from_chars(name.data(), name.data() + name.size(), pid);
    if (r.ec != std::errc{} || r.ptr != name.data() + name.size()) continue;
    const auto f = read_stat(static_cast<pid_t>(pid));
    if (f && f->pgrp == pgid && runs(f->state)) members.push_back(static_cast<pid_t>(pid));
  }
  return members;
}

std::vector<pid_t> live_processes_with_argument(const std::string& option, const std::string& value) {
  std::vector<pid_t> found;
  const std::string needle = option + '\0' + value + '\0';
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator("/proc", ec)) {
    const std::string name = entry.path().filename().string();
    pid_t pid = 0;
    if (std::from_chars(name.data(), name.data() + name.size(), pid).ec != std::errc{} || pid == ::getpid()) continue;
    std::ifstream in(entry.path() / "cmdline", std::ios::binary);
    const std::string cmdline{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
    if (cmdline.find(needle) != std::string::npos && process_alive(pid)) found.push_back(pid);
  }
  return found;
}

}  // namespace flightsim::launcher
