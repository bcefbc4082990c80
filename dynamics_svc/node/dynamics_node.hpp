// SPDX-License-Identifier: MIT
// dynamics_svc's DDS adapter: gathers forces(n) from every rank, hands their rank-ordered
// sum to RigidBody6Dof and publishes state(n+1) (DESIGN §2, step 2). No physics here.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>

#include "scenario/scenario.hpp"

namespace flightsim::dynamics {

struct NodeOptions {
  int domain_id = 0;
  std::string run_id;
  std::filesystem::path out_dir;   // trajectory.csv and the checkpoints' dynamics.ckpt go here when set
  std::filesystem::path scenario_file;  // its hash marks the checkpoints
  std::int64_t resume_at = -1;     // go on from the checkpoint of this step (-1: from the start)
  bool rejoin_points = false;      // write the rejoin point after every step (needs out_dir)
  bool rejoin = false;             // go on from the rejoin point, the rest of the run still running
};

// Runs the whole flight; returns the process exit code. Throws on bus errors and timeouts, and
// util::CheckpointError when the checkpoint to resume from is missing, damaged or of another run.
// A stop asked on the bus (bus/run_stop.hpp) ends it, status 0, at a step it checkpoints.
// Rejoining, it publishes again the last state it had published (readers drop what they already
// have) and takes forces and rotor_cmd of that step from their writers' transient-local history.
int run_dynamics_node(const scenario::Scenario& s, const NodeOptions& options);

}  // namespace flightsim::dynamics
