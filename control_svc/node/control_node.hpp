// SPDX-License-Identifier: MIT
// control_svc's DDS adapter: answers state(n) with rotor_cmd(n) (DESIGN §2, step 3).
// Closed-loop laws also read forces(n) of every rank (measured lift for the captive trim,
// and the load column of control.csv): the ranks publish forces(n) before they wait for
// rotor_cmd(n), so this adds no cycle. rotor_cmd(n) carries the mission's DOF modes for
// the step n → n+1 (its typed `dofs`: free, fixed or prescribed at a rate, for x, y, z, roll,
// yaw, pitch); dynamics_svc applies them when the scenario has a mission. Phase changes and
// rotor stops go out as events.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>

#include "scenario/scenario.hpp"

namespace flightsim::control {

struct NodeOptions {
  int domain_id = 0;
  std::string run_id;
  std::filesystem::path out_dir;  // control.csv (closed-loop laws) and the checkpoints' control.ckpt go here when set
  std::filesystem::path scenario_file;  // its hash marks the checkpoints
  std::int64_t resume_at = -1;          // go on from the checkpoint of this step (-1: from the start)
  bool rejoin_points = false;           // write the rejoin point after every step (needs out_dir)
  bool rejoin = false;                  // go on from the rejoin point, the rest of the run still running
};

// Throws on bus errors and timeouts, and util::CheckpointError when the checkpoint to resume
// from is missing, damaged or of another run. A stop on the bus (bus/run_stop.hpp) ends it,
// status 0, at the step the run stops at, its checkpoint written. Rejoining, it answers again the
// state after its rejoin point (from the dynamics' transient-local history): a rotor_cmd it may
// have sent already goes out twice, the same bytes, and readers drop the copy.
int run_control_node(const scenario::Scenario& s, const NodeOptions& options);

}  // namespace flightsim::control
