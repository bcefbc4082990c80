// SPDX-License-Identifier: MIT
// The rotor models a scenario can name (solver.rotor_model): one line each.
#include "flight/rotor_model.hpp"
#include "flight/rotor_models/actuator_disks.hpp"
#include "flight/rotor_models/body_only.hpp"
#include "flight/rotor_models/resolved_rotors.hpp"
#include "flight/rotor_commands.hpp"
#include "scenario/scenario.hpp"

#include <array>
#include <stdexcept>

namespace flightsim::solver {

namespace {

using Factory = std::unique_ptr<RotorModel> (*)(const RotorModelContext&);

std::unique_ptr<RotorModel> actuator_disks(const RotorModelContext& c) {
  return std::make_unique<ActuatorDisks>(make_actuator_disk_set(c.scenario, c.scales, c.run.solver()), c.run, c.scales,
                                         hover_commands(c.scenario.aircraft, c.scales));
}

std::unique_ptr<RotorModel> resolved_rotors(const RotorModelContext& c) {
  return std::make_unique<ResolvedRotors>(resolved_rotor_setup(c.scenario, c.scales), c.run, c.body);
}

struct Registration {
  scenario::RotorModel model;
  Factory make;
};

constexpr std::array<Registration, 2> registry{{
    {scenario::RotorModel::actuator_disk, &actuator_disks},
    {scenario::RotorModel::resolved, &resolved_rotors},
}};

}  // namespace

std::unique_ptr<RotorModel> make_rotor_model(const RotorModelContext& c) {
  if (c.scenario.aircraft.rotors.empty()) return std::make_unique<BodyOnly>(c.run);
  for (const Registration& r : registry)
    if (r.model == c.scenario.solver.rotor_model) return r.make(c);
  throw std::invalid_argument("solver.rotor_model: no rotor model is registered for this value (rotor_model_registry.cpp)");
}

}  // namespace flightsim::solver
