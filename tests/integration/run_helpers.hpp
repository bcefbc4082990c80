// SPDX-License-Identifier: MIT
// Running `flightsim` from a test as a user would, and looking at what it leaves behind.
#pragma once

#include <sys/types.h>

#include <chrono>
#include <filesystem>
#include <string>
#include <vector>

namespace flightsim::testing {

struct LauncherRun {
  pid_t pid = 0;
  std::filesystem::path output;      // the launcher's stdout+stderr
};

// Starts `flightsim run <scenario> --out <out> --run-id <run_id> --quiet <extra...>`.
LauncherRun start_launcher(const std::filesystem::path& scenario, const std::filesystem::path& out,
                           const std::string& run_id, const std::vector<std::string>& extra = {});

// Waits for the launcher's exit status (signal -> 128 + sig); -1 on timeout.
int wait_launcher(const LauncherRun& run, std::chrono::milliseconds timeout);

// Messages of topic rt/flightsim/<topic> in a recording, as `recorder info` counts them (0: none).
long recorded_messages(const std::filesystem::path& recording, const std::string& topic);

// Any program (looked up on PATH) with stdout and stderr into `output`; wait with wait_launcher.
LauncherRun start_process(std::vector<std::string> argv, const std::filesystem::path& output);

// True while the launcher process exists and is not a zombie.
bool launcher_running(const LauncherRun& run);

// pids of live processes whose command line contains `needle` (excluding this process).
std::vector<pid_t> processes_with(const std::string& needle);

// Waits until no process mentions `needle`; returns the stragglers still alive at the end.
std::vector<pid_t> wait_gone(const std::string& needle, std::chrono::milliseconds timeout);

std::string read_file(const std::filesystem::path& file);

// Lines of a text file (0 when it is missing): a growing trajectory.csv says the run steps.
std::size_t line_count(const std::filesystem::path& file);

// What a shell command prints on stdout, then "\nexit <status>".
std::string command_output(const std::string& command);

// The live process of run `run_id` whose program is `program` (mpirun also under its other
// names, mpiexec and orterun); 0 if none.
pid_t find_run_process(const std::string& run_id, const std::string& program);

// A run id unique to this test process and call.
std::string unique_run_id(const std::string& prefix);

// A fresh, empty temporary folder.
std::filesystem::path temp_folder(const std::string& name);

}  // namespace flightsim::testing
