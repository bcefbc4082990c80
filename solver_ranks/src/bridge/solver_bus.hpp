// SPDX-License-Identifier: MIT
// The rank's DDS adapter (STYLE §3.2 service adapter): forces out, state and rotor commands
// in, run info from rank 0, heartbeat. Converts between the idl samples and the solver's
// non-dimensional poses and patch forces (ReferenceScales); no numerics.
#pragma once

#include "flight/flight_types.hpp"
#include "bus/heartbeat.hpp"
#include "bus/run_stop.hpp"
#include "bus/step_collector.hpp"
#include "bus/step_timeouts.hpp"
#include "bus/writer.hpp"
#include "mesh/wall_surface.hpp"
#include "numerics/nondim.hpp"
#include "sampling/lattice_sampler.hpp"
#include "scenario/scenario.hpp"

#include <optional>
#include <span>
#include <string>
#include <vector>

namespace flightsim::solver {

class SolverBus {
 public:
  SolverBus(const scenario::Scenario& s, int domain_id, const std::string& run_id, int rank, int ranks);

  // Rank 0 only: the run-wide, once-only data; run_info announces the surface's triangles and
  // names the rotor model ("actuator_disk", "resolved", "fixture").
  void publish_run_info(const scenario::Scenario& s, const std::string& run_id, std::size_t surface_triangles,
                        const std::string& rotor_model);
  void publish_surface(const WallSurface& surface, double length_m);
  // This rank's share of each part's load (flight/part_loads.hpp: wall patches, then rotors).
  void publish_forces(std::int64_t step, double time_s, std::span<const PartLoad> parts);
  // This rank's slab of a sampled lattice ("volume" or "plane_<k>", one of lattice_count sent
  // per step), 16-bit quantised per quantity (speeds in m/s, p and the Q-criterion in solver
  // units, as the viewer's iso values are given).
  void publish_field(std::int64_t step, double time_s, const LatticeSampler& sampler, const ReferenceScales& scales,
                     const std::string& lattice, int lattice_count);
  // A recorded run: before the first forces, wait for the run's readers of them (the recorder
  // among them), as every lock-step writer does (service/recording_gate.hpp).
  void wait_for_run_readers(const scenario::Scenario& s);
  // A flight resumed at `step`: its first two steps wait as long as a start's (peers are starting).
  void resume_from(std::int64_t step) { timeouts_.first_step = step; }
  [[nodiscard]] msg::State wait_state(std::int64_t step);
  [[nodiscard]] msg::RotorCmd wait_rotor_cmd(std::int64_t step);
  // Whether the run stops at this step (bus/run_stop.hpp); asked once state(step) has arrived.
  [[nodiscard]] bool stops_at(std::int64_t step) { return stop_.stops_at(step); }
  void beat(const std::string& state, std::int64_t step, const std::string& detail = {});
  void flush();

 private:
  int rank_, ranks_;
  bus::Participant participant_;
  bus::Writer<msg::Forces> forces_;
  std::optional<bus::Writer<msg::FieldSlice>> field_;
  bus::Heartbeat heartbeat_;
  bus::StepCollector<msg::State> states_;
  bus::StepCollector<msg::RotorCmd> commands_;
  bus::StopListener stop_;
  std::optional<bus::Writer<msg::RunInfo>> run_info_;
  std::optional<bus::Writer<msg::SurfaceMesh>> surface_;
  bus::StepTimeouts timeouts_;
};

// A state sample as the flight driver's BodyState (SI, unchanged).
[[nodiscard]] BodyState body_state_of(const msg::State& s);
// One command per aircraft rotor, matched by name; a rotor the sample does not name keeps its
// hover rpm and collective.
[[nodiscard]] std::vector<RotorCommand> rotor_commands_of(const msg::RotorCmd& cmd, const scenario::Aircraft& aircraft);
// The default rotor model name of run_info for a scenario's solver.rotor_model.
[[nodiscard]] std::string rotor_model_name(const scenario::Scenario& s);

}  // namespace flightsim::solver
