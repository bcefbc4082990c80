// SPDX-License-Identifier: MIT
#include "bridge/run_on_bus.hpp"

#include "bridge/bus_step_port.hpp"
#include "bridge/solver_bus.hpp"
#include "flight/flight_driver.hpp"
#include "flight/flow_flight_setup.hpp"
#include "mesh/gmsh_reader.hpp"
#include "run/flow_run.hpp"

#include <spdlog/spdlog.h>

#include <chrono>

namespace flightsim::solver {

namespace {

// The mesh file is in metres; the solver works in units of the reference length.
Mesh load_scaled_mesh(const std::filesystem::path& file, double length_m) {
  RawMesh raw = read_gmsh_file(file);
  for (auto* c : {&raw.nodes.x, &raw.nodes.y, &raw.nodes.z})
    for (double& v : *c) v /= length_m;
  return build_mesh(raw);
}

}  // namespace

int run_on_bus(const scenario::Scenario& s, const util::ProcessOptions& opt, int rank, int ranks) {
  const scenario::EulerConfig& e = s.solver.euler;
  const ReferenceScales scales{.length_m = s.aircraft.reference_length_m};
  const auto t0 = std::chrono::steady_clock::now();
  Mesh mesh = load_scaled_mesh(e.mesh_file, scales.length_m);
  // The viewer's aircraft: rank 0 reads the whole mesh like every rank, before it is partitioned.
  const WallSurface surface = rank == 0 ? wall_surface(mesh) : WallSurface{};
  FlowRun run(std::move(mesh), MPI_COMM_WORLD, scheme_of(e),
              e.dual_time,
              BoundaryData{{1.0, scales.speed_to_nondim(s.wind.velocity_m_s[0]),
                            scales.speed_to_nondim(s.wind.velocity_m_s[1]),
                            scales.speed_to_nondim(s.wind.velocity_m_s[2]), scales.p_inf()}},
              {.dir = opt.out_dir.empty() ? std::filesystem::path{} : opt.out_dir / "flow", .scales = scales});
  if (rank == 0)
    spdlog::info("mesh {}: {} cells, {} ranks, rank 0 owns {} (+{} halo), set up in {:.2f} s", e.mesh_file.string(),
                 run.global_cells(), ranks, run.mesh().n_owned,
                 run.mesh().n_cells() - run.mesh().n_owned,
                 std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  if (rank == 0 && run.solver().multigrid())
    for (int l = 0; l < run.solver().multigrid()->levels(); ++l)
      spdlog::info("multigrid level {}: rank 0's {} owned cells in {} groups", l + 1,
                   l == 0 ? run.mesh().n_owned : run.solver().multigrid()->cells(l - 1), run.solver().multigrid()->cells(l));

  SolverBus bus(s, opt.domain_id >= 0 ? opt.domain_id : s.bus.domain_id, opt.run_id, rank, ranks);
  if (rank == 0) {
    bus.publish_surface(surface, scales.length_m);
    bus.publish_run_info(s, opt.run_id, surface.triangle_count(), rotor_model_name(s));
  }
  bus.wait_for_run_readers(s);
  if (opt.resume_at >= 0) bus.resume_from(opt.resume_at);
  const FieldSink field_sink = [&](std::int64_t step, double time_s, const LatticeSampler& sampler,
                                   const std::string& lattice, int count) {
    bus.publish_field(step, time_s, sampler, scales, lattice, count);
  };
  FlowFlight flight(run, flow_flight_setup(s, opt.out_dir, field_sink));
  BusStepPort port(bus, s.aircraft);
  return fly(port, flight,
             {.steps = s.time.steps, .log_steps = rank == 0, .resume_at = opt.resume_at,
              .checkpoint_every = opt.out_dir.empty() ? 0 : scenario::checkpoint_every_steps(s.run, s.time)});
}

}  // namespace flightsim::solver
