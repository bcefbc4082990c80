// SPDX-License-Identifier: MIT
// The options every flightsim process takes, so that each one runs by hand with the same
// flags the launcher gives it (on this host or another).
#pragma once

#include <filesystem>
#include <string>

#include <CLI/CLI.hpp>

namespace flightsim::util {

struct ProcessOptions {
  std::filesystem::path scenario;   // the scenario YAML (required)
  std::string run_id;               // DDS partition run/<run_id> (required)
  int domain_id = -1;               // -1: take bus.domain_id from the scenario
  std::filesystem::path out_dir;    // where this process writes its outputs ("" = none)
  std::string log_level;            // "" = the scenario's output.log_level
  // Go on from the run's checkpoint of this step (<out>/checkpoints/step_<n>/), -1: start.
  long long resume_at = -1;
  // dynamics_svc and control_svc (DESIGN §2, a restarted service rejoins): write a rejoin point
  // after every step (<out>/checkpoints/rejoin/<who>.ckpt), and go on from it into a run whose
  // other processes still run.
  bool rejoin_points = false;
  bool rejoin = false;
};

// Adds --scenario, --run-id, --domain, --out, --log-level and --resume-at to `app`, and, for a
// service that can rejoin a running run, --rejoin-points and --rejoin.
void add_process_options(CLI::App& app, ProcessOptions& options, bool rejoins = false);

// Parses the command line. Returns -1 to go on, or the status to exit with: 0 after
// --help, 2 for bad options (printed with the usage), like every other bad input.
[[nodiscard]] int parse_command_line(CLI::App& app, int argc, char** argv);

// A run id made of the UTC time and the pid, e.g. 20261212T171500-4242.
[[nodiscard]] std::string make_run_id();

}  // namespace flightsim::util
