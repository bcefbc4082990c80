// SPDX-License-Identifier: MIT
// Wire samples -> the viewer's domain types (no DDS entities here, only the generated types).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "flightsim/msg/FieldSlice.h"
#include "flightsim/msg/RotorCmd.h"
#include "flightsim/msg/RunInfo.h"
#include "flightsim/msg/State.h"
#include "flightsim/msg/SurfaceMesh.h"
#include "viewer_svc/node/field_assembler.hpp"
#include "viewer_svc/src/flight_history.hpp"
#include "viewer_svc/src/scene_builder.hpp"
#include "viewer_svc/src/vortex_ring.hpp"

namespace flightsim::viewer {

[[nodiscard]] BodySample from_msg(const msg::State& s);
[[nodiscard]] RotorSample from_msg(const msg::RotorCmd& c);
[[nodiscard]] AircraftSurface from_msg(const msg::SurfaceMesh& m);
[[nodiscard]] std::vector<RotorGeometry> rotors_from_msg(const msg::RunInfo& info);

// What the scene builder draws for step n from what a consumer of the run's messages holds
// (the viewer, the Foxglove bridge); pointers into the arguments.
[[nodiscard]] SceneInputs scene_inputs(std::int64_t step, const CompleteField* field, const FlightHistory& history,
                                       const std::vector<RotorGeometry>& rotors,
                                       const std::optional<AircraftSurface>& surface,
                                       const std::optional<msg::RunInfo>& run_info);

// One rank's block of `lattice` as a FieldSlice (quantised to 16 bits between each
// quantity's min and max), for fixtures and the benchmark. Blocks split z into rank_count slabs.
[[nodiscard]] msg::FieldSlice to_field_slice(const Lattice& lattice, std::int64_t step, double time_s, int rank, int rank_count,
                                             const std::string& lattice_name = "volume", int lattice_count = 1);

}  // namespace flightsim::viewer
