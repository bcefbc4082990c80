// SPDX-License-Identifier: MIT
#pragma once
// The scenario's `viewer:` section.
#include "scenario/detail/yaml_reader.hpp"
#include "scenario/scenario.hpp"

namespace flightsim::scenario::detail {

void read_viewer(const Field& field, ViewerSettings& viewer);

}  // namespace flightsim::scenario::detail
