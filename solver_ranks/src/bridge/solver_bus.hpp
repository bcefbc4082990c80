// SPDX-License-Identifier: MIT
// The rank's DDS adapter (STYLE §3.2 service adapter): forces out, state and rotor commands
// in, run info from rank 0, heartbeat. Converts between the idl samples and the solver's
// non-dimensional poses and patch forces (ReferenceScales); no numerics.
#pragma once

#include "assembly/wall_forces.hpp"
#include "bus/heartbeat.hpp"
#include "bus/step_collector.hpp"
#include "bus/step_timeouts.hpp"
#include "bus/writer.hpp"
#include "mesh/mesh.hpp"
#include "mesh/wall_surface.hpp"
#include "motion/rigid_pose.hpp"
#include "numerics/nondim.hpp"
#include "rotor/actuator_disk.hpp"
#include "sampling/lattice_sampler.hpp"
#include "scenario/scenario.hpp"

#include <optional>
#include <span>
#include <string>

namespace flightsim::solver {

class SolverBus {
 public:
  SolverBus(const scenario::Scenario& s, int domain_id, const std::string& run_id, int rank, int ranks);

  // Rank 0 only: the run-wide, once-only data; run_info announces the surface's triangles.
  void publish_run_info(const scenario::Scenario& s, const std::string& run_id, std::size_t surface_triangles);
  void publish_surface(const WallSurface& surface, double length_m);
  // Wall patches by name, then each rotor's load (part = rotor name) if rotors are modelled.
  // A patch with patch_rotor[k] >= 0 is a resolved rotor's wall: its load is in that rotor's
  // part, not sent on its own.
  void publish_forces(std::int64_t step, double time_s, const Mesh& mesh, std::span<const PatchForce> forces,
                      const ReferenceScales& scales, const scenario::Aircraft& aircraft,
                      std::span<const RotorLoad> rotor_loads, const RigidPose& pose,
                      std::span<const int> patch_rotor = {});
  // This rank's slab of a sampled lattice ("volume" or "plane_<k>", one of lattice_count sent
  // per step), 16-bit quantised per quantity (speeds in m/s, p and the Q-criterion in solver
  // units, as the viewer's iso values are given).
  void publish_field(std::int64_t step, double time_s, const LatticeSampler& sampler, const ReferenceScales& scales,
                     const std::string& lattice, int lattice_count);
  // A recorded run: before the first forces, wait for the run's readers of them (the recorder
  // among them), as every lock-step writer does (service/recording_gate.hpp).
  void wait_for_run_readers(const scenario::Scenario& s);
  [[nodiscard]] msg::State wait_state(std::int64_t step);
  [[nodiscard]] msg::RotorCmd wait_rotor_cmd(std::int64_t step);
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
  std::optional<bus::Writer<msg::RunInfo>> run_info_;
  std::optional<bus::Writer<msg::SurfaceMesh>> surface_;
  bus::StepTimeouts timeouts_;
};

// Pose of the body (the mesh's frame, origin at the CG) from a state, in solver units.
[[nodiscard]] RigidPose pose_of(const msg::State& s, const ReferenceScales& scales);

}  // namespace flightsim::solver
