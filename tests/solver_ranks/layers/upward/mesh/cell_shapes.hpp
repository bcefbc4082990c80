// SPDX-License-Identifier: MIT
// A layering test's input (not built): the mesh layer reaching up into time.
#pragma once
#include "geometry/vec3.hpp"
#include "time/flow_solver.hpp"
