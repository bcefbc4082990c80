// SPDX-License-Identifier: MIT
// The shape of every service's main (STYLE §3.9 D): signals blocked first, options
// parsed, scenario validated (exit 2 before any DDS work), logging set up, the node run,
// and every failure turned into one clear log line and a non-zero exit status:
//   2 bad input, 1 runtime failure (a missing peer is a timeout with its name), 130 stopped.
#pragma once

#include <exception>
#include <filesystem>
#include <string>

#include <CLI/CLI.hpp>
#include <spdlog/spdlog.h>

#include "bus/dds_security.hpp"
#include "bus/step_collector.hpp"
#include "scenario/load_scenario.hpp"
#include "util/log.hpp"
#include "util/process_options.hpp"
#include "util/stop_flag.hpp"

namespace flightsim::service {

inline std::string level_name(scenario::LogLevel level) {
  switch (level) {
    case scenario::LogLevel::trace: return "trace";
    case scenario::LogLevel::debug: return "debug";
    case scenario::LogLevel::info: return "info";
    case scenario::LogLevel::warn: return "warn";
    case scenario::LogLevel::error: return "error";
  }
  return "info";
}

// run(scenario, options, domain_id) -> exit code
template <class Run>
int service_main(int argc, char** argv, const std::string& who, const std::string& description, Run&& run) {
  util::block_stop_signals();  // before DDS starts threads, so they inherit the mask
  CLI::App app{description};
  util::ProcessOptions opt;
  const bool in_lock_step = who == "dynamics_svc" || who == "control_svc";
  util::add_process_options(app, opt, in_lock_step);
  if (const int code = util::parse_command_line(app, argc, argv); code >= 0) return code;
  const scenario::Scenario s = scenario::load_scenario_or_exit(opt.scenario);
  bus::use_security(s.bus.security);  // before any participant exists
  // A signal to every process of the run (a cluster's time limit) stops it with a checkpoint.
  if (in_lock_step)
    util::stop_with_checkpoint_first(std::chrono::milliseconds(static_cast<long>(1000 * (s.bus.peer_timeout_s + 10.0))));
  const std::string level = opt.log_level.empty() ? level_name(s.output.log_level) : opt.log_level;
  std::filesystem::path log_file;
  if (!opt.out_dir.empty()) {
    std::filesystem::create_directories(opt.out_dir / "logs");
    log_file = opt.out_dir / "logs" / (who + ".log");
  }
  util::init_logging(who, level, log_file);
  try {
    return run(s, opt, opt.domain_id >= 0 ? opt.domain_id : s.bus.domain_id);
  } catch (const bus::StopRequested&) {
    spdlog::warn("stopped by signal {}", util::stop_signal());
    return 130;
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return 1;
  }
}

}  // namespace flightsim::service
