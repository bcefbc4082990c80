// SPDX-License-Identifier: MIT
#pragma once
// One rank's part of a partitioned flow run: local mesh and halo exchange, the FlowSolver,
// VTU/PVTU/PVD output, checkpoints, and the failure policy (STYLE §3.5): on a numerical
// breakdown every rank writes a last VTU and a checkpoint into <out>/failure, then RunFailure
// is thrown on every rank with the bad cell's description. Every call is collective.
#include "io/checkpoint.hpp"
#include "io/vtu_writer.hpp"
#include "numerics/nondim.hpp"
#include "parallel/distribute.hpp"
#include "time/flow_solver.hpp"

#include <filesystem>
#include <optional>

namespace flightsim::solver {

class RunFailure : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct RunOutputParams {
  std::filesystem::path dir;     // VTU series and checkpoints go here (empty: no output)
  std::string stem = "flow";
  ReferenceScales scales{};      // the mesh is in units of scales.length_m
};

class FlowRun {
 public:
  FlowRun(const Mesh& global, MPI_Comm comm, const SchemeParams& scheme, const DualTimeParams& time,
          const BoundaryData& bc, RunOutputParams out);
  FlowRun(const FlowRun&) = delete;
  FlowRun& operator=(const FlowRun&) = delete;

  [[nodiscard]] FlowSolver& solver() noexcept { return solver_; }
  [[nodiscard]] const Mesh& mesh() const noexcept { return rank_mesh_.mesh; }
  [[nodiscard]] std::uint64_t global_cells() const noexcept { return rank_mesh_.global_cells; }
  [[nodiscard]] int rank() const noexcept { return rank_mesh_.exchange->rank(); }
  [[nodiscard]] int ranks() const noexcept { return rank_mesh_.exchange->size(); }
  [[nodiscard]] CheckpointIdentity identity() const noexcept;

  // q^n -> q^{n+1} at time t_next; on breakdown writes the failure files and throws RunFailure.
  InnerStats advance(double dt, const RigidPose& next, double t_next);
  // The same with a pose per zone (FlowSolver::advance_zones).
  InnerStats advance_zones(double dt, std::span<const RigidPose> next, double t_next);

  // VTU piece of this rank, and (rank 0) the PVTU and the PVD entry for time t (non-dim).
  void write_output(double t);
  void write_checkpoint(const std::filesystem::path& dir, double t, std::span<const double> extra = {});
  // Restores the solver; returns the stored time. CheckpointError on every rank if any fails.
  double read_checkpoint(const std::filesystem::path& dir, std::vector<double>* extra = nullptr);

 private:
  void write_vtu(const std::filesystem::path& dir, const std::string& name, double t, bool with_q);

  RankMesh rank_mesh_;
  FlowSolver solver_;
  RunOutputParams out_;
  std::optional<PvdSeries> series_;
  int outputs_ = 0;
};

}  // namespace flightsim::solver
