// SPDX-License-Identifier: MIT
#pragma once
// A flight's FlowFlightSetup from its scenario: still air moving with the wind, the rotor model
// the scenario names, the output cadences of solver.euler and the viewer's lattices of output.
#include "flight/flow_flight.hpp"
#include "scenario/scenario.hpp"

#include <filesystem>

namespace flightsim::solver {

// `out_dir` empty: no files. `s` must outlive the setup (its rotor model is made from it).
[[nodiscard]] FlowFlightSetup flow_flight_setup(const scenario::Scenario& s, const std::filesystem::path& out_dir,
                                                FieldSink field_sink);

// The scheme options of solver.euler.
[[nodiscard]] SchemeParams scheme_of(const scenario::EulerConfig& e);

}  // namespace flightsim::solver
