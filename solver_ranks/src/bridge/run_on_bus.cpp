// SPDX-License-Identifier: MIT
#include "bridge/run_on_bus.hpp"

#include "bridge/resolved_flight.hpp"
#include "bridge/rotor_loads_csv.hpp"
#include "bridge/rotor_setup.hpp"
#include "bridge/solver_bus.hpp"
#include "mesh/gmsh_reader.hpp"
#include "run/flow_run.hpp"

#include <spdlog/spdlog.h>

#include <chrono>
#include <deque>
#include <fstream>
#include <optional>

namespace flightsim::solver {

namespace {

// The mesh file is in metres; the solver works in units of the reference length.
Mesh load_scaled_mesh(const std::filesystem::path& file, double length_m) {
  RawMesh raw = read_gmsh_file(file);
  for (auto* c : {&raw.nodes.x, &raw.nodes.y, &raw.nodes.z})
    for (double& v : *c) v /= length_m;
  return build_mesh(raw);
}

// Where a rank's step time goes (DESIGN §6: the flight benchmark reports the split).
struct StepTiming {
  double solver_s = 0.0, sources_s = 0.0, bus_s = 0.0, imbalance_s = 0.0, field_s = 0.0;
  long steps = 0, inner_iterations = 0;
  // Adds the time since `since` to `bucket` and restarts the clock.
  void add(double& bucket, std::chrono::steady_clock::time_point& since) {
    const auto now = std::chrono::steady_clock::now();
    bucket += std::chrono::duration<double>(now - since).count();
    since = now;
  }
  [[nodiscard]] double per_step(double total) const { return steps ? total / steps : 0.0; }
};

void write_timing(const std::filesystem::path& file, const StepTiming& t, std::size_t cells, int ranks) {
  std::ofstream out(file);
  out << "{\"steps\": " << t.steps << ", \"cells\": " << cells << ", \"ranks\": " << ranks
      << ", \"inner_iterations_per_step\": " << (t.steps ? double(t.inner_iterations) / t.steps : 0.0)
      << ", \"solver_s_per_step\": " << t.per_step(t.solver_s) << ", \"sources_s_per_step\": "
      << t.per_step(t.sources_s) << ", \"bus_wait_s_per_step\": " << t.per_step(t.bus_s)
      << ", \"rank_wait_s_per_step\": " << t.per_step(t.imbalance_s)
      << ", \"field_sampling_s_per_step\": " << t.per_step(t.field_s) << "}\n";
}

SchemeParams scheme_of(const scenario::EulerConfig& e) {
  SchemeParams p;
  switch (e.reconstruction) {
    case scenario::Reconstruction::limited: p.reconstruction = Reconstruction::limited; break;
    case scenario::Reconstruction::unlimited: p.reconstruction = Reconstruction::unlimited; break;
    case scenario::Reconstruction::first_order: p.reconstruction = Reconstruction::first_order; break;
  }
  switch (e.gradients) {
    case scenario::Gradients::least_squares: p.gradients = GradientScheme::least_squares; break;
    case scenario::Gradients::green_gauss: p.gradients = GradientScheme::green_gauss; break;
    case scenario::Gradients::green_gauss_lsq_corrected: p.gradients = GradientScheme::green_gauss_lsq_corrected; break;
  }
  return p;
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
              DualTimeParams{.cfl = e.cfl, .max_inner = e.max_inner, .tolerance = e.tolerance},
              BoundaryData{{1.0, scales.speed_to_nondim(s.wind.velocity_m_s[0]),
                            scales.speed_to_nondim(s.wind.velocity_m_s[1]),
                            scales.speed_to_nondim(s.wind.velocity_m_s[2]), scales.p_inf()}},
              {.dir = opt.out_dir.empty() ? std::filesystem::path{} : opt.out_dir / "flow", .scales = scales});
  if (rank == 0)
    spdlog::info("mesh {}: {} cells, {} ranks, rank 0 owns {} (+{} halo), set up in {:.2f} s", e.mesh_file.string(),
                 run.global_cells(), ranks, run.mesh().n_owned,
                 run.mesh().n_cells() - run.mesh().n_owned,
                 std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());

  SolverBus bus(s, opt.domain_id >= 0 ? opt.domain_id : s.bus.domain_id, opt.run_id, rank, ranks);
  if (rank == 0) {
    bus.publish_surface(surface, scales.length_m);
    bus.publish_run_info(s, opt.run_id, surface.triangle_count());
  }
  bus.wait_for_run_readers(s);
  bus.beat("waiting", -1, "for state of step 0");
  msg::State state = bus.wait_state(0);
  const double dt = scales.time_to_nondim(s.time.dt_s);
  FlowSolver& solver = run.solver();
  solver.set_pose(pose_of(state, scales));
  const Primitive still = {1.0, scales.speed_to_nondim(s.wind.velocity_m_s[0]),
                           scales.speed_to_nondim(s.wind.velocity_m_s[1]),
                           scales.speed_to_nondim(s.wind.velocity_m_s[2]), scales.p_inf()};
  solver.set_state([&](double, double, double) { return still; });
  double t = scales.time_to_nondim(state.time_s());
  // Actuator disks: forces(n) carry the loads of q^n under the last command; the command of
  // step n then sets the sources for the step to n + 1.
  std::optional<ActuatorDiskSet> disks;
  std::vector<DiskCommand> commands;
  if (s.solver.rotor_model == scenario::RotorModel::actuator_disk && !s.aircraft.rotors.empty()) {
    disks.emplace(make_actuator_disks(s, scales, solver));
    if (rank == 0)
      for (const ActuatorDisk& d : disks->disks())
        spdlog::info("actuator disk {}: {} x {} stations ({} borrow their ring's cells), slab {:.3f} m thick, {} cells",
                     d.rotor().name, d.radial_stations(), d.azimuthal_stations(), d.borrowed_stations(),
                     scales.length_to_si(d.thickness()), d.global_cells());
    disk_commands(nullptr, s.aircraft, scales, commands);
  }
  // Resolved rotors: zones turning behind sliding interfaces, substeps per flight step.
  std::optional<ResolvedFlight> resolved;
  std::vector<double> omega, tilt;
  if (s.solver.rotor_model == scenario::RotorModel::resolved && !s.aircraft.rotors.empty()) {
    resolved.emplace(s, scales, run, pose_of(state, scales));
    disk_commands(nullptr, s.aircraft, scales, commands);
    if (rank == 0)
      spdlog::info("resolved rotors: {} behind sliding interfaces ({}), {} solver substeps per flight step of {} s",
                   s.aircraft.rotors.size(), s.solver.resolved.conservative ? "conservative fluxes" : "eq. (4) ghost states",
                   resolved->substeps(), s.time.dt_s);
  }
  std::optional<RotorLoadsCsv> loads_csv;
  std::vector<std::string> rotor_names;
  for (const scenario::RotorSpec& r : s.aircraft.rotors) rotor_names.push_back(r.name);
  if ((resolved || disks) && rank == 0 && !opt.out_dir.empty())
    loads_csv.emplace(opt.out_dir / "rotor_loads.csv", rotor_names, disks.has_value());
  std::vector<double> angles(rotor_names.size()), tilts(rotor_names.size());  // for rotor_loads.csv
  if (e.output_every > 0) run.write_output(t);
  // The viewer's lattice, in body axes (the scenario's field_origin_m, field_spacing_m), and
  // its optional planes.
  std::optional<LatticeSampler> sampler;
  std::deque<LatticeSampler> plane_samplers;
  if (s.output.field_every > 0) {
    const auto& o = s.output;
    const Vec3 lo{scales.length_to_nondim(o.field_origin_m[0]), scales.length_to_nondim(o.field_origin_m[1]),
                  scales.length_to_nondim(o.field_origin_m[2])};
    const Vec3 sp{scales.length_to_nondim(o.field_spacing_m[0]), scales.length_to_nondim(o.field_spacing_m[1]),
                  scales.length_to_nondim(o.field_spacing_m[2])};
    const LatticeGeometry volume{lo, sp, {o.field_dims[0], o.field_dims[1], o.field_dims[2]}};
    sampler.emplace(run.mesh(), volume, solver.exchange());
    for (const scenario::FieldPlane& p : o.field_planes)
      plane_samplers.emplace_back(run.mesh(), plane_lattice(volume, p.normal_axis, scales.length_to_nondim(p.offset_m), p.dims),
                                  solver.exchange());
  }
  StepTiming timing;
  for (std::int64_t n = 0; n < s.time.steps; ++n) {
    bus.beat("running", n);
    const RigidPose pose = solver.pose();
    std::span<const RotorLoad> rotor_loads;
    auto clock = std::chrono::steady_clock::now();
    if (solver.exchange()) {  // waits for the slowest rank: kept out of the other buckets
      double none = 0.0;
      solver.exchange()->sum(std::span<double>(&none, 1));
    }
    timing.add(timing.imbalance_s, clock);
    if (disks) {
      rotor_loads = disks->evaluate(commands, body_motion(state, pose, scales), solver, false);
      const auto whole = summed_over_ranks(rotor_loads, solver.exchange(), false);
      for (std::size_t i = 0; i < tilts.size() && i < disks->disks().size(); ++i) tilts[i] = disks->disks()[i].tilt();
      if (loads_csv) loads_csv->write(n, state.time_s(), angles, tilts, whole, scales);
    }
    timing.add(timing.sources_s, clock);
    std::vector<RotorLoad> resolved_loads;
    const auto wall = resolved ? resolved->patch_forces() : solver.wall_forces(pose.translation);
    if (resolved) {
      rotor_loads = resolved_loads = resolved->rotor_loads();
      const auto whole = summed_over_ranks(rotor_loads, solver.exchange(), true);
      for (std::size_t i = 0; i < angles.size(); ++i) angles[i] = resolved->rotors().angle(i), tilts[i] = resolved->rotors().tilt(i);
      if (loads_csv) loads_csv->write(n, state.time_s(), angles, tilts, whole, scales);
    }
    timing.add(timing.solver_s, clock);
    bus.publish_forces(n, state.time_s(), run.mesh(), wall, scales, s.aircraft, rotor_loads, pose,
                       resolved ? resolved->patch_rotor() : std::span<const int>{});
    if (sampler && n % s.output.field_every == 0) {
      const int lattices = 1 + static_cast<int>(plane_samplers.size());
      const GradientField& gradients = solver.state_gradients();  // once for all lattices (a halo exchange and a pass)
      sampler->sample(solver.conserved(), solver.gas(), pose, gradients, solver.zone_poses());
      bus.publish_field(n, state.time_s(), *sampler, scales, "volume", lattices);
      for (std::size_t k = 0; k < plane_samplers.size(); ++k) {
        plane_samplers[k].sample(solver.conserved(), solver.gas(), pose, gradients, solver.zone_poses());
        bus.publish_field(n, state.time_s(), plane_samplers[k], scales, "plane_" + std::to_string(k), lattices);
      }
      timing.add(timing.field_s, clock);
    }
    const msg::RotorCmd cmd = bus.wait_rotor_cmd(n);
    timing.add(timing.bus_s, clock);
    if (disks) {
      disk_commands(&cmd, s.aircraft, scales, commands);
      (void)disks->evaluate(commands, body_motion(state, pose, scales), solver, true);
      for (std::size_t i = 0; i < angles.size() && i < commands.size(); ++i)
        if (!commands[i].stopped) angles[i] += commands[i].omega * dt;  // for rotor_loads.csv
    }
    if (resolved) {
      disk_commands(&cmd, s.aircraft, scales, commands);
      omega.clear(), tilt.clear();
      for (const DiskCommand& c : commands) omega.push_back(c.stopped ? 0.0 : c.omega), tilt.push_back(c.tilt);
      if (n == 0) resolved->place_nacelles(tilt, pose);  // start where the first command holds them
    }
    timing.add(timing.sources_s, clock);
    const double t_from = t;
    state = bus.wait_state(n + 1);
    timing.add(timing.bus_s, clock);
    t = scales.time_to_nondim(state.time_s());
    try {
      // A resolved step takes long: "computing" beats keep the other processes' waits open.
      const auto beat = [&](int k, int m) { bus.beat("computing", n, "substep " + std::to_string(k) + "/" + std::to_string(m)); };
      const InnerStats st = resolved ? resolved->advance(dt, pose, pose_of(state, scales), t_from, omega, tilt, beat)
                                     : run.advance(dt, pose_of(state, scales), t);
      timing.add(timing.solver_s, clock);
      timing.inner_iterations += st.iterations;
      ++timing.steps;
      if (rank == 0)
        spdlog::info("step {}: {} inner iterations, residual {:.3e} -> {:.3e}", n + 1, st.iterations,
                     st.residual_first, st.residual_last);
    } catch (const RunFailure& f) {
      spdlog::error("solver stopped at step {}: {}", n + 1, f.what());
      bus.beat("failed", n, f.what());
      return 3;
    }
    if (e.output_every > 0 && (n + 1) % e.output_every == 0) run.write_output(t);
    if (e.checkpoint_every > 0 && (n + 1) % e.checkpoint_every == 0 && !opt.out_dir.empty())
      run.write_checkpoint(opt.out_dir / "flow" / "checkpoint", t);
  }
  bus.beat("done", s.time.steps);
  bus.flush();
  if (rank == 0) {
    spdlog::info("step time split (rank 0, {} steps, {:.2f} inner iterations per step): solver {:.4f} s, rotor "
                 "sources {:.4f} s, bus wait {:.4f} s, waiting for the other ranks {:.4f} s, field sampling {:.4f} s per step",
                 timing.steps, timing.steps ? double(timing.inner_iterations) / timing.steps : 0.0,
                 timing.per_step(timing.solver_s), timing.per_step(timing.sources_s), timing.per_step(timing.bus_s),
                 timing.per_step(timing.imbalance_s), timing.per_step(timing.field_s));
    if (!opt.out_dir.empty()) write_timing(opt.out_dir / "solver_timing.json", timing, run.global_cells(), ranks);
  }
  return 0;
}

}  // namespace flightsim::solver
