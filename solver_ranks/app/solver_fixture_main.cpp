// SPDX-License-Identifier: MIT
// solver_fixture: plays the flow solver's part of the step protocol (DESIGN §2) with real
// MPI ranks, each publishing its share of a known load (fixture/fixture_load.hpp): the flight
// driver over the bus port, with the known loads as its model. `solver.model: fixture` in a
// scenario runs it instead of solver_ranks. Same options as every process (--help).
#include "bridge/bus_step_port.hpp"
#include "bridge/solver_bus.hpp"
#include "fixture/known_loads_flight.hpp"
#include "flight/flight_driver.hpp"
#include "service/mpi_rank_main.hpp"
#include "util/checkpoint_file.hpp"

int main(int argc, char** argv) {
  using namespace flightsim;
  return service::mpi_rank_main(
      argc, argv, "solver_fixture", "solver_fixture: the flow solver's stand-in on the bus (known loads, real MPI ranks)",
      [](const scenario::Scenario& s, const util::ProcessOptions& opt, int rank, int ranks) {
        solver::SolverBus bus(s, opt.domain_id >= 0 ? opt.domain_id : s.bus.domain_id, opt.run_id, rank, ranks);
        if (rank == 0) bus.publish_run_info(s, opt.run_id, 0, "fixture");
        bus.wait_for_run_readers(s);
        if (opt.resume_at >= 0) bus.resume_from(opt.resume_at);
        const bool keeps = !opt.out_dir.empty();
        fixture::KnownLoadsFlight flight(s, MPI_COMM_WORLD, rank, ranks,
                                         keeps ? util::checkpoint_root(opt.out_dir) : std::filesystem::path{},
                                         keeps ? util::file_hash(opt.scenario) : 0);
        solver::BusStepPort port(bus, s.aircraft);
        return solver::fly(port, flight,
                           {.steps = s.time.steps, .resume_at = opt.resume_at,
                            .checkpoint_every = keeps ? scenario::checkpoint_every_steps(s.run, s.time) : 0});
      });
}
