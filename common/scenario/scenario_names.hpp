// SPDX-License-Identifier: MIT
// The spelling of every enum value in scenario files, in one table per enum. The loader
// parses with these tables and to_resolved_yaml writes with them, so the two cannot drift.
#pragma once

#include <array>
#include <span>
#include <string_view>

#include "scenario/scenario.hpp"

namespace flightsim::scenario {

template <class E>
struct EnumName {
  E value;
  std::string_view name;
};

template <class E>
constexpr std::span<const EnumName<E>> enum_names() noexcept;

namespace names {
inline constexpr std::array<EnumName<AircraftKind>, 2> aircraft_kind{
    {{AircraftKind::multicopter, "multicopter"}, {AircraftKind::tiltrotor, "tiltrotor"}}};
inline constexpr std::array<EnumName<HubType>, 2> hub_type{
    {{HubType::rigid, "rigid"}, {HubType::gimballed, "gimballed"}}};
inline constexpr std::array<EnumName<SolverModel>, 2> solver_model{
    {{SolverModel::fixture, "fixture"}, {SolverModel::euler, "euler"}}};
inline constexpr std::array<EnumName<RotorModel>, 2> rotor_model{
    {{RotorModel::resolved, "resolved"}, {RotorModel::actuator_disk, "actuator_disk"}}};
inline constexpr std::array<EnumName<Reconstruction>, 3> reconstruction{
    {{Reconstruction::limited, "limited"}, {Reconstruction::unlimited, "unlimited"},
     {Reconstruction::first_order, "first_order"}}};
inline constexpr std::array<EnumName<Gradients>, 4> gradients{
    {{Gradients::least_squares, "least_squares"}, {Gradients::least_squares_nodes, "least_squares_nodes"},
     {Gradients::green_gauss, "green_gauss"}, {Gradients::green_gauss_lsq_corrected, "green_gauss_lsq_corrected"}}};
inline constexpr std::array<EnumName<Limiter>, 2> limiter{
    {{Limiter::barth_jespersen, "barth_jespersen"}, {Limiter::venkatakrishnan, "venkatakrishnan"}}};
inline constexpr std::array<EnumName<solver::InnerScheme>, 3> inner_scheme{
    {{solver::InnerScheme::rk2, "rk2"}, {solver::InnerScheme::lusgs, "lusgs"},
     {solver::InnerScheme::newton_krylov, "newton_krylov"}}};
inline constexpr std::array<EnumName<ControlLaw>, 3> control_law{
    {{ControlLaw::open_loop, "open_loop"},
     {ControlLaw::octorotor_pd, "octorotor_pd"},
     {ControlLaw::tiltrotor, "tiltrotor"}}};
inline constexpr std::array<EnumName<DofMode>, 3> dof_mode{
    {{DofMode::free, "free"}, {DofMode::fixed, "fixed"}, {DofMode::prescribed, "prescribed"}}};
inline constexpr std::array<EnumName<Allocation>, 2> allocation{
    {{Allocation::fixed, "fixed"}, {Allocation::failure_aware, "failure_aware"}}};
inline constexpr std::array<EnumName<PhaseKind>, 5> phase_kind{{{PhaseKind::captive_trim, "captive_trim"},
                                                                {PhaseKind::hover, "hover"},
                                                                {PhaseKind::descent, "descent"},
                                                                {PhaseKind::forward, "forward"},
                                                                {PhaseKind::turn, "turn"}}};
inline constexpr std::array<EnumName<TrimBy>, 2> trim_by{{{TrimBy::rpm, "rpm"}, {TrimBy::collective, "collective"}}};
inline constexpr std::array<EnumName<TurnMode>, 2> turn_mode{
    {{TurnMode::accelerating, "accelerating"}, {TurnMode::constant_speed, "constant_speed"}}};
inline constexpr std::array<EnumName<TurnYaw>, 3> turn_yaw{
    {{TurnYaw::held, "held"}, {TurnYaw::free, "free"}, {TurnYaw::coordinated, "coordinated"}}};
inline constexpr std::array<EnumName<LogLevel>, 5> log_level{
    {{LogLevel::trace, "trace"},
     {LogLevel::debug, "debug"},
     {LogLevel::info, "info"},
     {LogLevel::warn, "warn"},
     {LogLevel::error, "error"}}};
}  // namespace names

template <> constexpr std::span<const EnumName<AircraftKind>> enum_names() noexcept { return names::aircraft_kind; }
template <> constexpr std::span<const EnumName<HubType>> enum_names() noexcept { return names::hub_type; }
template <> constexpr std::span<const EnumName<SolverModel>> enum_names() noexcept { return names::solver_model; }
template <> constexpr std::span<const EnumName<RotorModel>> enum_names() noexcept { return names::rotor_model; }
template <> constexpr std::span<const EnumName<ControlLaw>> enum_names() noexcept { return names::control_law; }
template <> constexpr std::span<const EnumName<Reconstruction>> enum_names() noexcept { return names::reconstruction; }
template <> constexpr std::span<const EnumName<Gradients>> enum_names() noexcept { return names::gradients; }
template <> constexpr std::span<const EnumName<Limiter>> enum_names() noexcept { return names::limiter; }
template <> constexpr std::span<const EnumName<solver::InnerScheme>> enum_names() noexcept { return names::inner_scheme; }
template <> constexpr std::span<const EnumName<DofMode>> enum_names() noexcept { return names::dof_mode; }
template <> constexpr std::span<const EnumName<LogLevel>> enum_names() noexcept { return names::log_level; }
template <> constexpr std::span<const EnumName<Allocation>> enum_names() noexcept { return names::allocation; }
template <> constexpr std::span<const EnumName<PhaseKind>> enum_names() noexcept { return names::phase_kind; }
template <> constexpr std::span<const EnumName<TrimBy>> enum_names() noexcept { return names::trim_by; }
template <> constexpr std::span<const EnumName<TurnMode>> enum_names() noexcept { return names::turn_mode; }
template <> constexpr std::span<const EnumName<TurnYaw>> enum_names() noexcept { return names::turn_yaw; }

// The file spelling of `value`, e.g. name_of(SolverModel::euler) == "euler".
template <class E>
[[nodiscard]] constexpr std::string_view name_of(E value) noexcept {
  for (const auto& entry : enum_names<E>()) {
    if (entry.value == value) return entry.name;
  }
  return "?";
}

}  // namespace flightsim::scenario
