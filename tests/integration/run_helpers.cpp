// SPDX-License-Identifier: MIT
#include "run_helpers.hpp"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cstdio>
#include <fstream>
#include <regex>
#include <sstream>
#include <thread>

extern char** environ;

namespace flightsim::testing {
namespace fs = std::filesystem;

LauncherRun start_launcher(const fs::path& scenario, const fs::path& out, const std::string& run_id,
                           const std::vector<std::string>& extra) {
  std::vector<std::string> args = {std::string(FLIGHTSIM_BIN_DIR) + "/flightsim", "run", scenario.string(),
                                   "--out", out.string(), "--run-id", run_id, "--quiet"};
  args.insert(args.end(), extra.begin(), extra.end());
  return start_process(std::move(args), out.string() + ".launcher.txt");
}

long recorded_messages(const fs::path& recording, const std::string& topic) {
  const std::string info = command_output(std::string(FLIGHTSIM_BIN_DIR) + "/recorder info " + recording.string());
  std::smatch m;
  if (!std::regex_search(info, m, std::regex("rt/flightsim/" + topic + "\\s+\\S+\\s+(\\d+)"))) return 0;
  return std::stol(m[1].str());
}

LauncherRun start_process(std::vector<std::string> args, const fs::path& output) {
  LauncherRun run;
  run.output = output;
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, run.output.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
  if (posix_spawnp(&run.pid, argv[0], &actions, nullptr, argv.data(), environ) != 0) run.pid = 0;
  posix_spawn_file_actions_destroy(&actions);
  return run;
}

int wait_launcher(const LauncherRun& run, std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < deadline) {
    int status = 0;
    const pid_t r = waitpid(run.pid, &status, WNOHANG);
    if (r == run.pid) return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return -1;
}

namespace {
bool is_zombie_or_gone(pid_t pid) {
  std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
  std::string text((std::istreambuf_iterator<char>(stat)), std::istreambuf_iterator<char>());
  const auto paren = text.rfind(')');
  return paren == std::string::npos || paren + 2 >= text.size() || text[paren + 2] == 'Z';
}
}  // namespace

bool launcher_running(const LauncherRun& run) { return run.pid > 0 && !is_zombie_or_gone(run.pid); }

std::vector<pid_t> processes_with(const std::string& needle) {
  std::vector<pid_t> found;
  for (const auto& entry : fs::directory_iterator("/proc")) {
    const std::string name = entry.path().filename().string();
    if (name.find_first_not_of("0123456789") != std::string::npos) continue;
    const pid_t pid = std::stoi(name);
    if (pid == getpid()) continue;
    std::ifstream cmdline(entry.path() / "cmdline");
    std::string text((std::istreambuf_iterator<char>(cmdline)), std::istreambuf_iterator<char>());
    if (text.find(needle) == std::string::npos) continue;
    if (is_zombie_or_gone(pid)) continue;  // a zombie keeps its pid but no longer runs
    found.push_back(pid);
  }
  return found;
}

std::vector<pid_t> wait_gone(const std::string& needle, std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  std::vector<pid_t> alive = processes_with(needle);
  while (!alive.empty() && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    alive = processes_with(needle);
  }
  return alive;
}

std::string read_file(const fs::path& file) {
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

std::size_t line_count(const fs::path& file) {
  std::ifstream in(file);
  std::size_t n = 0;
  std::string line;
  while (std::getline(in, line)) ++n;
  return n;
}

std::string command_output(const std::string& command) {
  std::string out;
  if (FILE* pipe = popen(command.c_str(), "r")) {
    char buffer[512];
    while (fgets(buffer, sizeof buffer, pipe) != nullptr) out += buffer;
    out += "\nexit " + std::to_string(WEXITSTATUS(pclose(pipe)));
  }
  return out;
}

pid_t find_run_process(const std::string& run_id, const std::string& program) {
  for (const pid_t pid : processes_with(run_id)) {
    const std::string cmdline = read_file("/proc/" + std::to_string(pid) + "/cmdline");
    const std::string name = fs::path(cmdline.substr(0, cmdline.find('\0'))).filename().string();
    const bool mpi_alias = program == "mpirun" && (name == "mpiexec" || name == "orterun");
    if (name == program || mpi_alias) return pid;
  }
  return 0;
}

std::string unique_run_id(const std::string& prefix) {
  static std::atomic<int> counter{0};
  return prefix + "-" + std::to_string(getpid()) + "-" + std::to_string(counter++);
}

fs::path temp_folder(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("flightsim-test-" + std::to_string(getpid())) / name;
  fs::remove_all(dir);
  fs::create_directories(dir.parent_path());
  return dir;
}

}  // namespace flightsim::testing
