// SPDX-License-Identifier: MIT
// The scenario's sections other than the aircraft, one reader each. An absent section
// keeps the schema's defaults; a present one is read key by key onto them.
#pragma once

#include <optional>
#include <vector>

#include "scenario/detail/yaml_reader.hpp"
#include "scenario/scenario.hpp"

namespace flightsim::scenario::detail {

void read_time(const Field& field, TimeConfig& time);
void read_solver(const Field& field, SolverConfig& solver);
void read_bus(const Field& field, BusConfig& bus);
// run.*; the time section read first (the default checkpoint interval follows the flight's length).
void read_run(const Field& field, RunConfig& run, const TimeConfig& time);
void default_checkpoints(RunConfig& run, const TimeConfig& time);
void read_initial(const Field& field, InitialState& initial);
void read_dynamics(const Field& field, DynamicsConfig& dynamics);
void read_wind(const Field& field, WindConfig& wind);
// Which of the lattice's placement keys the file gave (the loader fills in the others).
struct OutputRefs {
  bool origin_given = false, spacing_given = false;
};
OutputRefs read_output(const Field& field, OutputConfig& output);
// The default lattice: a cube of side 1.5 L centred 0.25 L below the CG.
void fill_field_lattice(const OutputRefs& given, double reference_length_m, OutputConfig& output);

// What the control section names that only the aircraft can check: the law (against the
// aircraft kind) and the keys of open_loop.rpm_per_rotor (against the rotor names).
struct ControlRefs {
  std::optional<Field> law;
  std::vector<MapEntry> per_rotor;
};
[[nodiscard]] ControlRefs read_control(const Field& field, ControlConfig& control);

}  // namespace flightsim::scenario::detail
