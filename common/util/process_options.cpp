// SPDX-License-Identifier: MIT
#include "util/process_options.hpp"

#include <chrono>
#include <ctime>

#include <unistd.h>

namespace flightsim::util {

void add_process_options(CLI::App& app, ProcessOptions& options, bool rejoins) {
  app.add_option("--scenario", options.scenario, "scenario YAML file")->required()->check(CLI::ExistingFile);
  app.add_option("--run-id", options.run_id, "run id; the DDS partition is run/<run-id>")->required();
  app.add_option("--domain", options.domain_id, "DDS domain id (default: the scenario's bus.domain_id)")
      ->check(CLI::Range(0, 232));
  app.add_option("--out", options.out_dir, "run folder for this process's outputs");
  app.add_option("--log-level", options.log_level, "trace, debug, info, warn or error (default: the scenario's)")
      ->check(CLI::IsMember({"trace", "debug", "info", "warn", "error"}));
  app.add_option("--resume-at", options.resume_at,
                 "go on from the run's checkpoint of this step (<out>/checkpoints/step_<n>/; needs --out)")
      ->check(CLI::NonNegativeNumber)
      ->needs(app.get_option("--out"));
  if (!rejoins) return;
  app.add_flag("--rejoin-points", options.rejoin_points,
               "write this service's rejoin point after every step (<out>/checkpoints/rejoin/; needs --out)")
      ->needs(app.get_option("--out"));
  app.add_flag("--rejoin", options.rejoin,
               "go on from this service's rejoin point into a run whose other processes still run (needs --out)")
      ->needs(app.get_option("--out"))
      ->excludes(app.get_option("--resume-at"));
}

int parse_command_line(CLI::App& app, int argc, char** argv) {
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  return -1;
}

std::string make_run_id() {
  const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm utc{};
  gmtime_r(&now, &utc);
  char text[32];
  std::strftime(text, sizeof text, "%Y%m%dT%H%M%S", &utc);
  return std::string(text) + "-" + std::to_string(getpid());
}

}  // namespace flightsim::util
