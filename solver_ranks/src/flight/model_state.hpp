// SPDX-License-Identifier: MIT
#pragma once
// A flight model's own state in a checkpoint (io/checkpoint.hpp keeps it beside the flow): the
// run's one way of writing a process's state as doubles (util/state_values.hpp).
#include "util/state_values.hpp"

namespace flightsim::solver {

using StateWriter = util::StateWriter;
using StateReader = util::StateReader;

}  // namespace flightsim::solver
