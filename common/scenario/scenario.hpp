// SPDX-License-Identifier: MIT
// The one scenario schema: a typed tree that mirrors the YAML file 1:1 (STYLE §3.6).
// Every value here is in SI units and radians; the loader (load_scenario.hpp) is the only
// code that sees raw text, units such as km/h, rpm or degrees, and enum spellings.
// Every struct compares memberwise (operator==), so a round trip can be checked whole.
#pragma once

#include "geometry/vec3.hpp"
#include "solver_params/dual_time_params.hpp"
#include <array>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <map>
#include <string>
#include <vector>

namespace flightsim::scenario {

using Mat3 = std::array<double, 9>;        // row-major

enum class AircraftKind { multicopter, tiltrotor };
// How a rotor's blades meet the shaft. rigid: the cyclic pitches rigid blades, whose uneven
// lift is a hub moment (a fixed-pitch propeller has no cyclic). gimballed (the V-22's
// proprotors): the blades flap freely as one disk, so in the quasi-steady response at zero
// hinge offset the tip-path plane follows the cyclic and the hub carries thrust and torque only.
enum class HubType { rigid, gimballed };
enum class SolverModel { fixture, euler };
enum class RotorModel { resolved, actuator_disk };
// MUSCL reconstruction: limited (Barth-Jespersen, for flows with shocks), unlimited (smooth
// low-Mach flows: rotor wakes, where the limiter's clipping at the disk and the slipstream
// edge adds numerical dissipation), or first order.
enum class Reconstruction { limited, unlimited, first_order };
// Cell gradients for MUSCL: weighted least squares (exact for linear fields, the default),
// Green-Gauss (the references' choice; about first order on tetrahedra), or Green-Gauss with
// a least-squares skewness correction.
enum class Gradients { least_squares, least_squares_nodes, green_gauss, green_gauss_lsq_corrected };
enum class Limiter { barth_jespersen, venkatakrishnan };
enum class ControlLaw { open_loop, octorotor_pd, tiltrotor };
// prescribed: only in mission phases (the rate comes from the phase's `prescribed`).
enum class DofMode { free, fixed, prescribed };
enum class Allocation { fixed, failure_aware };
enum class PhaseKind { captive_trim, hover, descent, forward, turn };
enum class TrimBy { rpm, collective };
enum class TurnMode { accelerating, constant_speed };
// The yaw target in a turn: held at the phase's attitude yaw; free (the yaw loop only damps the
// yaw rate: the air turns the heading); or coordinated (ψ̇ = −g tan φ_t / V, opt-in).
enum class TurnYaw { held, free, coordinated };
enum class PhaseEnd { never, after_s, at_s, stable, lift_balanced, speed_reached, yaw_beyond };
enum class LogLevel { trace, debug, info, warn, error };

// A nacelle that tilts its rotor (DESIGN §4 zone tree body -> tilt -> spin): the rotor and
// its zone turn about the line (pivot_m, axis) by the rotor command's tilt_rad, right-handed.
// The default axis -z turns an upward thrust forwards for a positive tilt (towards cruise).
struct NacelleTilt {
  Vec3 pivot_m{};                   // body axes, from the CG
  Vec3 axis{0.0, 0.0, -1.0};        // unit, body axes (normalised by the loader)
  bool operator==(const NacelleTilt&) const = default;
};

struct RotorSpec {
  std::string name;                 // e.g. FLU
  Vec3 hub_m{};                     // hub centre in body axes, from the CG
  Vec3 axis{0.0, 1.0, 0.0};         // unit thrust axis, body axes (normalised by the loader)
  int spin = 1;                     // +1: counter-clockwise seen from the thrust side; -1: clockwise
  double radius_m = 0.0;
  int blades = 0;
  double root_chord_m = 0.0;
  double tip_chord_m = 0.0;
  double root_cutout = 0.0;         // fraction of radius without blade
  double twist_rad = 0.0;           // linear, root to tip (negative: washout)
  double collective_rad = 0.0;      // blade pitch at 0.75 R
  std::string airfoil = "naca0012";
  double hover_rpm = 0.0;
  std::optional<NacelleTilt> tilt{};  // none: the rotor's axis is fixed in the body
  HubType hub = HubType::rigid;

  bool operator==(const RotorSpec&) const = default;
};

struct Aircraft {
  std::filesystem::path source_file;
  std::string name;
  AircraftKind kind = AircraftKind::multicopter;
  double reference_length_m = 0.0;  // L of DESIGN §4 (the aircraft length)
  Vec3 size_m{};                    // overall extent along x, y, z
  double mass_kg = 0.0;
  Mat3 inertia_kg_m2{};             // body axes, about the CG
  double thrust_coefficient_n_per_rpm2 = 0.0;   // T = A n² (octorotor study §3.3, trim)
  double torque_coefficient_nm_per_rpm2 = 0.0;  // Q = B n², reaction torque on the body
  std::vector<RotorSpec> rotors;

  bool operator==(const Aircraft&) const = default;
};

struct TimeConfig {
  double dt_s = 0.0;
  std::int64_t steps = 0;           // from `steps` or `duration_s` / dt_s

  bool operator==(const TimeConfig&) const = default;
};

// The flow solver's stand-in while the solver is being built, and in integration tests:
// rank r of N publishes share_r of a known load, share_r = (r + 1) / (N (N + 1) / 2).
struct FixtureConfig {
  Vec3 force_body_n{};              // constant force in body axes
  Vec3 moment_body_nm{};            // constant moment in body axes
  bool rotor_thrust = true;         // add T = A n² along each rotor axis from rotor_cmd

  bool operator==(const FixtureConfig&) const = default;
};

// The Euler flow solver's own parameters (solver.euler; solver_ranks reads them).
struct EulerConfig {
  std::filesystem::path mesh_file;  // Gmsh .msh v4 in metres (walls "wall*", far field "farfield*");
                                    // a relative path is taken from the scenario file's folder
  Reconstruction reconstruction = Reconstruction::limited;
  Gradients gradients = Gradients::least_squares;
  Limiter limiter = Limiter::barth_jespersen;  // of `limited` reconstruction
  double limiter_k = 0.3;                      // Venkatakrishnan's K (h in reference lengths)
  // cfl, max_inner and tolerance of the inner iterations (the solver's struct and defaults;
  // the file may set those three).
  solver::DualTimeParams dual_time{};
  int output_every = 0;             // VTU/PVTU every K steps (0: none)
  // Instead of mesh_file: coarse | medium | fine. The launcher meshes the aircraft with that
  // preset (bladeless rotor zones for actuator disks; cached) and names the file in the run's
  // resolved scenario.
  std::string mesh_preset;

  bool operator==(const EulerConfig&) const = default;
};

// Blade-element actuator disks (solver.actuator_disk): stations per disk and the slab of
// cells that takes the loads. 0 picks a value from the mesh near the disk.
struct ActuatorDiskConfig {
  int radial_stations = 0;
  int azimuthal_stations = 0;
  double thickness_m = 0.0;         // axial thickness of the source slab
  bool tip_loss = true;             // Prandtl's tip-loss factor on the blade-element loads

  bool operator==(const ActuatorDiskConfig&) const = default;
};

// Resolved rotors behind sliding interfaces (solver.resolved): a flight step is cut into
// solver substeps so that no rotor turns more than turn_per_substep_deg in one (the count is
// fixed for the flight, from the fastest rotor's hover rpm with a margin of a quarter, so
// that BDF2 keeps a constant step).
struct ResolvedRotorConfig {
  double turn_per_substep_deg = 5.0;
  int substeps = 0;                 // per flight step; 0: from turn_per_substep_deg
  bool conservative = false;        // fluxes per overlap piece instead of eq. (4) ghost states
  // Each blade in a pitch zone that turns by the command's collective and cyclic every substep
  // (meshed by the launcher with mesh_preset; a mesh_file must then hold pitch_<R>_<k> zones).
  // false: the blades stay at the aircraft's collective_rad as meshed. Not given in the file:
  // true for a tiltrotor, false for a multicopter (fixed-pitch propellers).
  bool blade_pitch = true;

  bool operator==(const ResolvedRotorConfig&) const = default;
};

struct SolverConfig {
  SolverModel model = SolverModel::fixture;
  int ranks = 2;
  RotorModel rotor_model = RotorModel::actuator_disk;
  FixtureConfig fixture;
  EulerConfig euler;                // read when model is euler
  ActuatorDiskConfig actuator_disk; // read when model is euler and rotor_model actuator_disk
  ResolvedRotorConfig resolved;     // read when model is euler and rotor_model resolved

  bool operator==(const SolverConfig&) const = default;
};

struct BusConfig {
  int domain_id = 0;
  double peer_timeout_s = 10.0;     // a peer silent for longer is reported missing by name
  double startup_timeout_s = 30.0;  // time for all processes to discover each other
  // DDS Security (issue 21): a folder with ca.pem, governance.smime, permissions.smime and
  // identities/<who>.pem + <who>.key.pem (scripts/make_test_pki.sh makes one); empty: off.
  std::filesystem::path security;

  bool operator==(const BusConfig&) const = default;
};

struct InitialState {
  Vec3 position_m{};
  Vec3 velocity_m_s{};
  double roll_rad = 0.0;            // about body x
  double yaw_rad = 0.0;             // about body y
  double pitch_rad = 0.0;           // about body z
  Vec3 body_rates_rad_s{};

  bool operator==(const InitialState&) const = default;
};

struct DynamicsConfig {
  double gravity_m_s2 = 9.80665;
  // x y z translation, then rotation about x y z (roll, yaw, pitch).
  std::array<DofMode, 6> dofs{DofMode::free, DofMode::free, DofMode::free,
                              DofMode::free, DofMode::free, DofMode::free};

  bool operator==(const DynamicsConfig&) const = default;
};

struct OpenLoopControl {
  double rpm = 0.0;                              // every rotor
  std::map<std::string, double> rpm_per_rotor;  // overrides, by rotor name
  double tilt_rad = 0.0;                         // nacelle tilt of every tilting rotor

  bool operator==(const OpenLoopControl&) const = default;
};

// One loop of a PD law: u = kp e + kd ė (+ ki ∫e dt). Units per loop in the law's config.
struct PdGains {
  double kp = 0.0;
  double kd = 0.0;
  double ki = 0.0;

  bool operator==(const PdGains&) const = default;
};

// Octorotor study §3.3: four manipulated variables (throttle, aileron, elevator, rudder) in
// rpm, mixed onto the rotors by M = M̄ᵀ(M̄M̄ᵀ)⁻¹ (eqs. 11–13) around the trim speed.
// Gains: attitude kp in rpm/rad, kd in rpm/(rad/s); altitude kp rpm/m, kd rpm/(m/s),
// ki rpm/(m s); climb_rate kp rpm/(m/s), kd rpm/(m/s²), ki rpm/m; speed kp rad/(m/s)
// (pitch per forward-speed error), kd rad/(m/s²).
struct OctorotorPdConfig {
  Allocation allocation = Allocation::fixed;  // failure_aware: re-solve without stopped rotors
  double trim_rpm = 0.0;                      // 0: from T = A n² at the aircraft's weight
  PdGains roll, pitch, yaw, altitude, climb_rate, speed;

  bool operator==(const OctorotorPdConfig&) const = default;
};

// Tiltrotor study §3.2: descent rate (or altitude) by collective, pitch by tilting both
// disks (longitudinal cyclic), roll by differential collective, yaw by differential cyclic.
// Gains in rad of blade angle per unit error: descent_rate per m/s, altitude per m,
// attitude per rad (kd per rad/s).
struct TiltrotorConfig {
  double collective_min_rad = 0.0;
  double collective_max_rad = 0.5235987755982988;  // 30°
  double cyclic_max_rad = 0.17453292519943295;     // 10°
  PdGains descent_rate, altitude, roll, pitch, yaw;

  bool operator==(const TiltrotorConfig&) const = default;
};

struct ControlConfig {
  ControlLaw law = ControlLaw::open_loop;
  double rpm_min = 0.0;
  double rpm_max = 4000.0;
  bool rpm_limited = true;          // false: no limits (reverse rotation allowed)
  OpenLoopControl open_loop;
  OctorotorPdConfig octorotor_pd;   // read when law is octorotor_pd
  TiltrotorConfig tiltrotor;        // read when law is tiltrotor

  bool operator==(const ControlConfig&) const = default;
};

struct WindConfig {
  Vec3 velocity_m_s{};              // constant wind, inertial axes

  bool operator==(const WindConfig&) const = default;
};

// "Stable": every listed error within its bound, continuously for hold_s.
struct StableCondition {
  double hold_s = 0.5;
  double attitude_rad = 0.008726646259971648;  // 0.5° on roll, pitch and yaw
  double rate_rad_s = 0.017453292519943295;    // 1°/s on every body rate
  double altitude_m = 0.05;                    // altitude error (hover phases)
  double vertical_speed_m_s = 0.05;

  bool operator==(const StableCondition&) const = default;
};

// When a phase ends (the next phase starts at that step). value: after_s and at_s in s,
// lift_balanced the relative tolerance |L − W| / W, speed_reached the speed window in m/s
// (003: 2 km/h), yaw_beyond the |yaw| in rad.
struct PhaseUntil {
  PhaseEnd kind = PhaseEnd::never;
  double value = 0.0;
  double hold_s = 0.0;              // lift_balanced: how long the tolerance must hold
  StableCondition stable;           // kind == stable

  bool operator==(const PhaseUntil&) const = default;
};

// One phase of a mission. Targets not used by the kind stay at their defaults:
//   captive_trim: trim_by (rpm | collective) at trim_rate_per_s until lift balances weight;
//   hover: altitude_m (absent: the altitude at the phase's start) and attitude;
//   descent: descent_rate_m_s (positive down) and attitude;
//   forward: speed_m_s along the heading, reached at pitch_rad (nose down < 0) at most;
//   turn: roll_rad, the yaw target held, free or coordinated (turn_yaw); accelerating keeps pitch_rad,
//         constant_speed holds speed_m_s.
struct MissionPhase {
  std::string name;
  PhaseKind kind = PhaseKind::hover;
  std::array<DofMode, 6> dofs{DofMode::free, DofMode::free, DofMode::free,
                              DofMode::free, DofMode::free, DofMode::free};  // captive_trim: fixed
  std::array<double, 6> prescribed{};  // rate of each prescribed DOF (m/s, rad/s)
  std::vector<std::string> stop_rotors;  // stopped at the phase's first step, for good
  bool has_altitude = false;
  double altitude_m = 0.0;
  double roll_rad = 0.0;
  double yaw_rad = 0.0;
  double pitch_rad = 0.0;
  double descent_rate_m_s = 0.0;
  double speed_m_s = 0.0;
  TurnMode turn_mode = TurnMode::accelerating;
  TurnYaw turn_yaw = TurnYaw::held;
  TrimBy trim_by = TrimBy::rpm;
  double trim_rate_per_s = 2.0;     // relative trim change per second per relative lift error
  double spin_up_s = 0.0;           // captive_trim: rotor speeds ramp up from 0 over this time first
                                    // (an impulsive start sends a pressure pulse through the domain)
  PhaseUntil until;

  bool operator==(const MissionPhase&) const = default;
};

// Phases in order; empty: the control law's default (hover where it starts, level).
struct MissionConfig {
  std::vector<MissionPhase> phases;

  bool operator==(const MissionConfig&) const = default;
};

// A plane sampled for the viewer besides the volume lattice (finer, at 2-D cost): normal to a
// body axis at offset_m, over the volume lattice's extent, dims points along the other two
// axes in x, y, z order.
struct FieldPlane {
  int normal_axis = 2;  // 0 x, 1 y, 2 z
  double offset_m = 0.0;
  std::array<int, 2> dims{128, 128};

  bool operator==(const FieldPlane&) const = default;
};

struct OutputConfig {
  bool record = true;               // MCAP recording of every topic
  bool video = true;
  // The Foxglove WebSocket bridge (`recorder bridge`) on this local port, 0: none. The
  // launcher's --foxglove [PORT] sets it.
  int foxglove_port = 0;
  LogLevel log_level = LogLevel::info;
  // Flow sampled for the viewer (field_slice) every K steps, 0: never; on a body-axes lattice
  // of field_dims points from field_origin_m (the corner of lowest x, y, z) at field_spacing_m.
  // Not given: a cube of side 1.5 L centred 0.25 L below the CG (the wake side), filled in
  // by the loader from the aircraft's reference length.
  int field_every = 0;
  std::array<int, 3> field_dims{64, 64, 64};
  Vec3 field_origin_m{0.0, 0.0, 0.0};
  Vec3 field_spacing_m{0.0, 0.0, 0.0};
  std::vector<FieldPlane> field_planes;

  bool operator==(const OutputConfig&) const = default;
};

// The viewer's picture (viewer_svc; its command-line flags override these). Quantities:
// speed, u, v, w (m/s), p and q_criterion (solver units, as the studies give them).
struct ViewerIsoSurface {
  std::string quantity;
  double value = 0.0;
  std::string colour_by;                        // "" : a fixed colour
  std::array<double, 2> colour_range{0.0, 50.0};
  double opacity = 1.0;
  bool operator==(const ViewerIsoSurface&) const = default;
};
struct ViewerPlane {
  std::string normal = "z";                     // x | y | z | none (body axes)
  double offset_m = 0.0;                        // along the normal
  std::string quantity = "speed";
  std::array<double, 2> colour_range{0.0, 50.0};
  int vector_stride = 6;                        // a velocity vector every n lattice points (0: none)
  bool operator==(const ViewerPlane&) const = default;
};
struct ViewerSettings {
  int width = 1280;
  int height = 720;
  double fps = 25.0;
  std::string codec = "avc1";                   // fourcc: avc1 = H.264 in MP4
  std::string camera = "chase";                 // chase | side | top
  double camera_distance_m = 0.0;               // 0: 3 x the reference length
  int render_every = 1;                         // draw every K-th complete field
  std::vector<ViewerIsoSurface> iso_surfaces{{"q_criterion", 0.01, "speed", {0.0, 50.0}, 1.0},
                                             {"speed", 25.0, "p", {0.6, 0.8}, 0.35}};
  ViewerPlane plane;
  double chart_window_s = 10.0;
  bool hud = true;
  int live_port = 0;                            // 0: no live page
  bool operator==(const ViewerSettings&) const = default;
};

// Whole-run checkpoints and restarts (run.*): every process saves its part at the same steps.
struct RunConfig {
  // A checkpoint every this much simulated time, rounded to whole steps (0: none). Not given:
  // about ten per flight for flights of 200 steps or more, none for shorter ones.
  double checkpoint_every_s = 0.0;
  int restarts = 0;  // the launcher resumes by itself after a process dies, up to this many times

  bool operator==(const RunConfig&) const = default;
};

// The steps between two checkpoints (0: none).
[[nodiscard]] std::int64_t checkpoint_every_steps(const RunConfig& run, const TimeConfig& time) noexcept;

struct Scenario {
  std::filesystem::path source_file;
  std::string name;
  std::string description;
  Aircraft aircraft;
  TimeConfig time;
  SolverConfig solver;
  BusConfig bus;
  InitialState initial;
  DynamicsConfig dynamics;
  ControlConfig control;
  MissionConfig mission;
  WindConfig wind;
  OutputConfig output;
  ViewerSettings viewer;
  RunConfig run;

  bool operator==(const Scenario&) const = default;
};

}  // namespace flightsim::scenario
