// SPDX-License-Identifier: MIT
#pragma once
// Checkpoint of one rank: a header that identifies the mesh (fingerprint), the decomposition
// (rank count, rank, partition hash, owned cells, local faces), then the solver's restart data
// (FlowSolver::restore) as raw doubles, so a restart continues bit for bit, then the caller's
// own state (the flight's rotor model: angles, last commands), and last a 64-bit FNV-1a
// checksum of everything before it, so a truncated file or a flipped bit is refused.
#include "time/flow_solver.hpp"
#include "util/checkpoint_file.hpp"

#include <filesystem>
#include <span>
#include <vector>
#include <stdexcept>
#include <string>

namespace flightsim::solver {

using CheckpointError = util::CheckpointError;

struct CheckpointIdentity {
  std::uint64_t mesh_fingerprint = 0;
  std::uint64_t partition_hash = 0;
  std::int32_t ranks = 1;
  std::int32_t rank = 0;
};

// dir/rank_<r>.ckpt, written to a temporary name and renamed.
[[nodiscard]] std::filesystem::path checkpoint_file(const std::filesystem::path& dir, int rank);

void write_checkpoint(const std::filesystem::path& dir, const CheckpointIdentity& id, const FlowSolver& solver,
                      double time, std::span<const double> extra = {});

// A rank's checkpoint as read and checked, not yet applied (applying it is collective: the
// sliding interfaces are coupled anew for the zones' poses).
struct CheckpointData {
  std::vector<RigidPose> zone_poses;
  long steps = 0;
  double time = 0.0;
  Field5 q, q_prev;
  std::vector<double> swept, extra;
};
// Not collective. Throws CheckpointError saying what differs (another mesh, rank count or
// decomposition; a missing, truncated or damaged file), naming the file. FlowRun::read_checkpoint
// applies it once every rank has read its own.
[[nodiscard]] CheckpointData load_checkpoint(const std::filesystem::path& dir, const CheckpointIdentity& id, const Mesh& mesh);

// A run's checkpoint folders (util/checkpoint_file.hpp): <root>/step_<n>/.
using util::checkpoint_step_dir;
using util::prune_checkpoints;

}  // namespace flightsim::solver
