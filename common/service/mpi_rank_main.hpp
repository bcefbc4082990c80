// SPDX-License-Identifier: MIT
// The shape of an MPI rank's main (solver_ranks, and solver_fixture standing in for it): as
// service_main, with MPI. Options and scenario first (exit 2 before MPI starts), then
// MPI_Init, a log per rank (solver_rank_<r>), the rank count checked against solver.ranks,
// and a failure on any one rank taken to every rank (MPI_Abort), so that none is left waiting
// in a collective. Needs MPI::MPI_CXX (its users link it).
#pragma once

#include <mpi.h>

#include <cstdio>
#include <exception>
#include <filesystem>
#include <functional>
#include <string>

#include <CLI/CLI.hpp>
#include <spdlog/spdlog.h>

#include "bus/dds_security.hpp"
#include "bus/step_collector.hpp"
#include "scenario/load_scenario.hpp"
#include "service/service_main.hpp"
#include "util/log.hpp"
#include "util/process_options.hpp"
#include "util/stop_flag.hpp"

namespace flightsim::service {

// run(scenario, options, rank, ranks) -> exit code. `bad_input` returns why the scenario
// cannot run on this program (empty: it can); checked before MPI, exit 2.
template <class Run>
int mpi_rank_main(int argc, char** argv, const std::string& program, const std::string& description, Run&& run,
                  const std::function<std::string(const scenario::Scenario&)>& bad_input = {}) {
  util::block_stop_signals();  // before DDS and MPI start threads, so they inherit the mask
  CLI::App app{description};
  util::ProcessOptions opt;
  util::add_process_options(app, opt);
  if (const int code = util::parse_command_line(app, argc, argv); code >= 0) return code;
  const scenario::Scenario s = scenario::load_scenario_or_exit(opt.scenario);
  bus::use_security(s.bus.security);  // before any participant exists
  if (bad_input) {
    if (const std::string why = bad_input(s); !why.empty()) {
      std::fprintf(stderr, "%s: %s\n", program.c_str(), why.c_str());
      return 2;
    }
  }
  // A signal to every process of the run (a cluster's time limit) stops it with a checkpoint.
  util::stop_with_checkpoint_first(std::chrono::milliseconds(static_cast<long>(1000 * (s.bus.peer_timeout_s + 10.0))));
  MPI_Init(&argc, &argv);
  int rank = 0, ranks = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &ranks);
  const std::string who = "solver_rank_" + std::to_string(rank);
  std::filesystem::path log_file;
  if (!opt.out_dir.empty()) {
    std::filesystem::create_directories(opt.out_dir / "logs");
    log_file = opt.out_dir / "logs" / (who + ".log");
  }
  util::init_logging(who, opt.log_level.empty() ? level_name(s.output.log_level) : opt.log_level, log_file);
  if (ranks != s.solver.ranks) {
    spdlog::error("started with {} MPI ranks but the scenario says solver.ranks = {}", ranks, s.solver.ranks);
    spdlog::default_logger()->flush();
    MPI_Abort(MPI_COMM_WORLD, 2);
  }
  int code = 0;
  try {
    code = run(s, opt, rank, ranks);
  } catch (const bus::StopRequested&) {
    spdlog::warn("{}: stopped by signal {}", who, util::stop_signal());
    spdlog::default_logger()->flush();
    MPI_Abort(MPI_COMM_WORLD, 130);
  } catch (const std::exception& e) {  // bus, mesh or checkpoint errors: one rank may be alone
    spdlog::error("{}: {}", who, e.what());
    spdlog::default_logger()->flush();
    MPI_Abort(MPI_COMM_WORLD, 1);
  }
  spdlog::default_logger()->flush();
  MPI_Finalize();
  return code;
}

}  // namespace flightsim::service
