// SPDX-License-Identifier: MIT
#include "scenario/to_resolved_yaml.hpp"

#include <yaml-cpp/yaml.h>

#include "scenario/detail/yaml_reader.hpp"
#include "scenario/scenario_names.hpp"

namespace flightsim::scenario {

namespace {

using detail::format_number;

// Numbers go out as their shortest exact text, so reading them back gives the same double.
void number(YAML::Emitter& out, std::string_view key, double value) {
  out << YAML::Key << std::string(key) << YAML::Value << format_number(value);
}

void text(YAML::Emitter& out, std::string_view key, const std::string& value) {
  out << YAML::Key << std::string(key) << YAML::Value << YAML::DoubleQuoted << value;
}

void vec3(YAML::Emitter& out, std::string_view key, const Vec3& v) {
  out << YAML::Key << std::string(key) << YAML::Value << YAML::Flow << YAML::BeginSeq;
  for (std::size_t c = 0; c < 3; ++c) out << format_number(v[c]);
  out << YAML::EndSeq;
}

template <class E>
void enumeration(YAML::Emitter& out, std::string_view key, E value) {
  out << YAML::Key << std::string(key) << YAML::Value << std::string(name_of(value));
}

void boolean(YAML::Emitter& out, std::string_view key, bool value) {
  out << YAML::Key << std::string(key) << YAML::Value << (value ? "true" : "false");
}

void rotor(YAML::Emitter& out, const RotorSpec& r) {
  out << YAML::BeginMap;
  text(out, "name", r.name);
  vec3(out, "hub_m", r.hub_m);
  vec3(out, "axis", r.axis);
  out << YAML::Key << "spin" << YAML::Value << r.spin;
  number(out, "radius_m", r.radius_m);
  out << YAML::Key << "blades" << YAML::Value << r.blades;
  number(out, "root_chord_m", r.root_chord_m);
  number(out, "tip_chord_m", r.tip_chord_m);
  number(out, "root_cutout", r.root_cutout);
  number(out, "twist_rad", r.twist_rad);
  number(out, "collective_rad", r.collective_rad);
  text(out, "airfoil", r.airfoil);
  number(out, "hover_rpm", r.hover_rpm);
  enumeration(out, "hub", r.hub);
  if (r.tilt) {
    out << YAML::Key << "tilt" << YAML::Value << YAML::BeginMap;
    vec3(out, "pivot_m", r.tilt->pivot_m);
    vec3(out, "axis", r.tilt->axis);
    out << YAML::EndMap;
  }
  out << YAML::EndMap;
}

void aircraft(YAML::Emitter& out, const Aircraft& a) {
  out << YAML::Key << "aircraft" << YAML::Value << YAML::BeginMap;
  text(out, "name", a.name);
  enumeration(out, "kind", a.kind);
  number(out, "reference_length_m", a.reference_length_m);
  vec3(out, "size_m", a.size_m);
  number(out, "mass_kg", a.mass_kg);
  out << YAML::Key << "inertia_kg_m2" << YAML::Value << YAML::Flow << YAML::BeginSeq;
  for (int r = 0; r < 3; ++r) {
    out << YAML::Flow << YAML::BeginSeq;
    for (int c = 0; c < 3; ++c) out << format_number(a.inertia_kg_m2[3 * r + c]);
    out << YAML::EndSeq;
  }
  out << YAML::EndSeq;
  number(out, "thrust_coefficient_n_per_rpm2", a.thrust_coefficient_n_per_rpm2);
  number(out, "torque_coefficient_nm_per_rpm2", a.torque_coefficient_nm_per_rpm2);
  out << YAML::Key << "rotors" << YAML::Value << YAML::BeginSeq;
  for (const RotorSpec& r : a.rotors) rotor(out, r);
  out << YAML::EndSeq << YAML::EndMap;
}

void gains(YAML::Emitter& out, std::string_view key, const PdGains& g) {
  out << YAML::Key << std::string(key) << YAML::Value << YAML::Flow << YAML::BeginMap;
  number(out, "kp", g.kp);
  number(out, "kd", g.kd);
  number(out, "ki", g.ki);
  out << YAML::EndMap;
}

void octorotor_pd(YAML::Emitter& out, const OctorotorPdConfig& pd) {
  out << YAML::Key << "octorotor_pd" << YAML::Value << YAML::BeginMap;
  enumeration(out, "allocation", pd.allocation);
  number(out, "trim_rpm", pd.trim_rpm);
  gains(out, "roll", pd.roll);
  gains(out, "pitch", pd.pitch);
  gains(out, "yaw", pd.yaw);
  gains(out, "altitude", pd.altitude);
  gains(out, "climb_rate", pd.climb_rate);
  gains(out, "speed", pd.speed);
  out << YAML::EndMap;
}

void tiltrotor(YAML::Emitter& out, const TiltrotorConfig& t) {
  out << YAML::Key << "tiltrotor" << YAML::Value << YAML::BeginMap;
  number(out, "collective_min_rad", t.collective_min_rad);
  number(out, "collective_max_rad", t.collective_max_rad);
  number(out, "cyclic_max_rad", t.cyclic_max_rad);
  gains(out, "descent_rate", t.descent_rate);
  gains(out, "altitude", t.altitude);
  gains(out, "roll", t.roll);
  gains(out, "pitch", t.pitch);
  gains(out, "yaw", t.yaw);
  out << YAML::EndMap;
}

void until(YAML::Emitter& out, const PhaseUntil& u) {
  out << YAML::Key << "until" << YAML::Value << YAML::BeginMap;
  switch (u.kind) {
    case PhaseEnd::never:
      break;
    case PhaseEnd::after_s:
      number(out, "after_s", u.value);
      break;
    case PhaseEnd::at_s:
      number(out, "at_s", u.value);
      break;
    case PhaseEnd::stable:
      out << YAML::Key << "stable" << YAML::Value << YAML::Flow << YAML::BeginMap;
      number(out, "hold_s", u.stable.hold_s);
      number(out, "attitude_rad", u.stable.attitude_rad);
      number(out, "rate_rad_s", u.stable.rate_rad_s);
      number(out, "altitude_m", u.stable.altitude_m);
      number(out, "vertical_speed_m_s", u.stable.vertical_speed_m_s);
      out << YAML::EndMap;
      break;
    case PhaseEnd::lift_balanced:
      out << YAML::Key << "lift_balanced" << YAML::Value << YAML::Flow << YAML::BeginMap;
      number(out, "tolerance", u.value);
      number(out, "hold_s", u.hold_s);
      out << YAML::EndMap;
      break;
    case PhaseEnd::speed_reached:
      number(out, "speed_within_m_s", u.value);
      break;
    case PhaseEnd::yaw_beyond:
      number(out, "yaw_beyond_rad", u.value);
      break;
  }
  out << YAML::EndMap;
}

void phase(YAML::Emitter& out, const MissionPhase& p) {
  constexpr std::string_view dof_keys[6] = {"x", "y", "z", "roll", "yaw", "pitch"};
  out << YAML::BeginMap;
  text(out, "name", p.name);
  enumeration(out, "kind", p.kind);
  out << YAML::Key << "dofs" << YAML::Value << YAML::Flow << YAML::BeginMap;
  for (std::size_t k = 0; k < 6; ++k) enumeration(out, dof_keys[k], p.dofs[k]);
  out << YAML::EndMap;
  out << YAML::Key << "prescribed" << YAML::Value << YAML::Flow << YAML::BeginMap;
  for (std::size_t k = 0; k < 6; ++k) {
    if (p.dofs[k] == DofMode::prescribed) number(out, dof_keys[k], p.prescribed[k]);
  }
  out << YAML::EndMap;
  out << YAML::Key << "stop_rotors" << YAML::Value << YAML::Flow << YAML::BeginSeq;
  for (const std::string& r : p.stop_rotors) out << YAML::DoubleQuoted << r;
  out << YAML::EndSeq;
  if (p.has_altitude) number(out, "altitude_m", p.altitude_m);
  out << YAML::Key << "attitude_rad" << YAML::Value << YAML::Flow << YAML::BeginMap;
  number(out, "roll", p.roll_rad);
  number(out, "yaw", p.yaw_rad);
  number(out, "pitch", p.pitch_rad);
  out << YAML::EndMap;
  // Kind-specific keys only where the kind reads them (the loader rejects the others).
  if (p.kind == PhaseKind::captive_trim) {
    enumeration(out, "trim_by", p.trim_by);
    number(out, "trim_rate_per_s", p.trim_rate_per_s);
    number(out, "spin_up_s", p.spin_up_s);
  }
  if (p.kind == PhaseKind::descent) number(out, "descent_rate_m_s", p.descent_rate_m_s);
  if (p.kind == PhaseKind::forward || p.kind == PhaseKind::turn) number(out, "speed_m_s", p.speed_m_s);
  if (p.kind == PhaseKind::turn) enumeration(out, "turn_mode", p.turn_mode);
  if (p.kind == PhaseKind::turn) enumeration(out, "turn_yaw", p.turn_yaw);
  if (p.until.kind != PhaseEnd::never) until(out, p.until);
  out << YAML::EndMap;
}

}  // namespace

std::string to_resolved_yaml(const Scenario& s) {
  YAML::Emitter out;
  out << YAML::BeginMap;
  text(out, "name", s.name);
  text(out, "description", s.description);
  aircraft(out, s.aircraft);

  out << YAML::Key << "time" << YAML::Value << YAML::BeginMap;
  number(out, "dt_s", s.time.dt_s);
  out << YAML::Key << "steps" << YAML::Value << s.time.steps << YAML::EndMap;

  out << YAML::Key << "solver" << YAML::Value << YAML::BeginMap;
  enumeration(out, "model", s.solver.model);
  out << YAML::Key << "ranks" << YAML::Value << s.solver.ranks;
  enumeration(out, "rotor_model", s.solver.rotor_model);
  out << YAML::Key << "fixture" << YAML::Value << YAML::BeginMap;
  vec3(out, "force_body_n", s.solver.fixture.force_body_n);
  vec3(out, "moment_body_nm", s.solver.fixture.moment_body_nm);
  boolean(out, "rotor_thrust", s.solver.fixture.rotor_thrust);
  out << YAML::EndMap;
  out << YAML::Key << "euler" << YAML::Value << YAML::BeginMap;
  text(out, "mesh_file", s.solver.euler.mesh_file.string());
  enumeration(out, "reconstruction", s.solver.euler.reconstruction);
  enumeration(out, "gradients", s.solver.euler.gradients);
  enumeration(out, "limiter", s.solver.euler.limiter);
  number(out, "limiter_k", s.solver.euler.limiter_k);
  enumeration(out, "inner", s.solver.euler.dual_time.inner);
  number(out, "cfl", s.solver.euler.dual_time.cfl);
  out << YAML::Key << "max_inner" << YAML::Value << s.solver.euler.dual_time.max_inner;
  number(out, "tolerance", s.solver.euler.dual_time.tolerance);
  out << YAML::Key << "multigrid_levels" << YAML::Value << s.solver.euler.dual_time.multigrid_levels;
  out << YAML::Key << "krylov_vectors" << YAML::Value << s.solver.euler.dual_time.krylov_vectors;
  out << YAML::Key << "output_every" << YAML::Value << s.solver.euler.output_every;
  if (!s.solver.euler.mesh_preset.empty()) text(out, "mesh_preset", s.solver.euler.mesh_preset);
  out << YAML::EndMap;
  out << YAML::Key << "actuator_disk" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "radial_stations" << YAML::Value << s.solver.actuator_disk.radial_stations;
  out << YAML::Key << "azimuthal_stations" << YAML::Value << s.solver.actuator_disk.azimuthal_stations;
  number(out, "thickness_m", s.solver.actuator_disk.thickness_m);
  boolean(out, "tip_loss", s.solver.actuator_disk.tip_loss);
  out << YAML::EndMap;
  out << YAML::Key << "resolved" << YAML::Value << YAML::BeginMap;
  number(out, "turn_per_substep_deg", s.solver.resolved.turn_per_substep_deg);
  out << YAML::Key << "substeps" << YAML::Value << s.solver.resolved.substeps;
  boolean(out, "conservative", s.solver.resolved.conservative);
  boolean(out, "blade_pitch", s.solver.resolved.blade_pitch);
  out << YAML::EndMap << YAML::EndMap;

  out << YAML::Key << "bus" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "domain_id" << YAML::Value << s.bus.domain_id;
  number(out, "peer_timeout_s", s.bus.peer_timeout_s);
  number(out, "startup_timeout_s", s.bus.startup_timeout_s);
  if (!s.bus.security.empty()) out << YAML::Key << "security" << YAML::Value << s.bus.security.string();
  out << YAML::EndMap;

  out << YAML::Key << "initial" << YAML::Value << YAML::BeginMap;
  vec3(out, "position_m", s.initial.position_m);
  vec3(out, "velocity_m_s", s.initial.velocity_m_s);
  out << YAML::Key << "attitude_rad" << YAML::Value << YAML::Flow << YAML::BeginMap;
  number(out, "roll", s.initial.roll_rad);
  number(out, "yaw", s.initial.yaw_rad);
  number(out, "pitch", s.initial.pitch_rad);
  out << YAML::EndMap;
  vec3(out, "body_rates_rad_s", s.initial.body_rates_rad_s);
  out << YAML::EndMap;

  out << YAML::Key << "dynamics" << YAML::Value << YAML::BeginMap;
  number(out, "gravity_m_s2", s.dynamics.gravity_m_s2);
  out << YAML::Key << "dofs" << YAML::Value << YAML::Flow << YAML::BeginMap;
  constexpr std::string_view dof_keys[6] = {"x", "y", "z", "roll", "yaw", "pitch"};
  for (std::size_t i = 0; i < 6; ++i) enumeration(out, dof_keys[i], s.dynamics.dofs[i]);
  out << YAML::EndMap << YAML::EndMap;

  out << YAML::Key << "control" << YAML::Value << YAML::BeginMap;
  enumeration(out, "law", s.control.law);
  number(out, "rpm_min", s.control.rpm_min);
  number(out, "rpm_max", s.control.rpm_max);
  boolean(out, "rpm_limited", s.control.rpm_limited);
  out << YAML::Key << "open_loop" << YAML::Value << YAML::BeginMap;
  number(out, "rpm", s.control.open_loop.rpm);
  out << YAML::Key << "rpm_per_rotor" << YAML::Value << YAML::Flow << YAML::BeginMap;
  for (const auto& [name, rpm] : s.control.open_loop.rpm_per_rotor) {
    out << YAML::Key << YAML::DoubleQuoted << name << YAML::Value << format_number(rpm);
  }
  out << YAML::EndMap;
  number(out, "tilt_rad", s.control.open_loop.tilt_rad);
  out << YAML::EndMap;
  octorotor_pd(out, s.control.octorotor_pd);
  tiltrotor(out, s.control.tiltrotor);
  out << YAML::EndMap;

  if (!s.mission.phases.empty()) {
    out << YAML::Key << "mission" << YAML::Value << YAML::BeginMap;
    out << YAML::Key << "phases" << YAML::Value << YAML::BeginSeq;
    for (const MissionPhase& p : s.mission.phases) phase(out, p);
    out << YAML::EndSeq << YAML::EndMap;
  }

  out << YAML::Key << "wind" << YAML::Value << YAML::BeginMap;
  vec3(out, "velocity_m_s", s.wind.velocity_m_s);
  out << YAML::EndMap;

  out << YAML::Key << "output" << YAML::Value << YAML::BeginMap;
  boolean(out, "record", s.output.record);
  boolean(out, "video", s.output.video);
  out << YAML::Key << "foxglove_port" << YAML::Value << s.output.foxglove_port;
  enumeration(out, "log_level", s.output.log_level);
  out << YAML::Key << "field_every" << YAML::Value << s.output.field_every;
  out << YAML::Key << "field_dims" << YAML::Value << YAML::Flow << YAML::BeginSeq << s.output.field_dims[0]
      << s.output.field_dims[1] << s.output.field_dims[2] << YAML::EndSeq;
  vec3(out, "field_origin_m", s.output.field_origin_m);
  vec3(out, "field_spacing_m", s.output.field_spacing_m);
  out << YAML::Key << "field_planes" << YAML::Value << YAML::BeginSeq;
  for (const FieldPlane& p : s.output.field_planes) {
    out << YAML::Flow << YAML::BeginMap << YAML::Key << "normal" << YAML::Value << std::string(1, static_cast<char>('x' + p.normal_axis))
        << YAML::Key << "offset_m" << YAML::Value << format_number(p.offset_m) << YAML::Key << "dims" << YAML::Value
        << YAML::Flow << YAML::BeginSeq << p.dims[0] << p.dims[1] << YAML::EndSeq << YAML::EndMap;
  }
  out << YAML::EndSeq;
  out << YAML::EndMap;

  const ViewerSettings& v = s.viewer;
  const auto range = [&](std::string_view key, const std::array<double, 2>& r) {
    out << YAML::Key << std::string(key) << YAML::Value << YAML::Flow << YAML::BeginSeq << format_number(r[0]) << format_number(r[1]) << YAML::EndSeq;
  };
  out << YAML::Key << "viewer" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "width" << YAML::Value << v.width;
  out << YAML::Key << "height" << YAML::Value << v.height;
  number(out, "fps", v.fps);
  text(out, "codec", v.codec);
  text(out, "camera", v.camera);
  number(out, "camera_distance_m", v.camera_distance_m);
  out << YAML::Key << "render_every" << YAML::Value << v.render_every;
  out << YAML::Key << "iso_surfaces" << YAML::Value << YAML::BeginSeq;
  for (const ViewerIsoSurface& iso : v.iso_surfaces) {
    out << YAML::Flow << YAML::BeginMap;
    text(out, "quantity", iso.quantity);
    number(out, "value", iso.value);
    text(out, "colour_by", iso.colour_by);
    range("colour_range", iso.colour_range);
    number(out, "opacity", iso.opacity);
    out << YAML::EndMap;
  }
  out << YAML::EndSeq;
  out << YAML::Key << "plane" << YAML::Value << YAML::BeginMap;
  text(out, "normal", v.plane.normal);
  number(out, "offset_m", v.plane.offset_m);
  text(out, "quantity", v.plane.quantity);
  range("colour_range", v.plane.colour_range);
  out << YAML::Key << "vector_stride" << YAML::Value << v.plane.vector_stride;
  out << YAML::EndMap;
  number(out, "chart_window_s", v.chart_window_s);
  boolean(out, "hud", v.hud);
  out << YAML::Key << "live_port" << YAML::Value << v.live_port;
  out << YAML::EndMap;

  out << YAML::Key << "run" << YAML::Value << YAML::BeginMap;
  number(out, "checkpoint_every_s", s.run.checkpoint_every_s);
  out << YAML::Key << "restarts" << YAML::Value << s.run.restarts;
  out << YAML::EndMap;

  out << YAML::EndMap;
  return "# flightsim resolved scenario: every default filled in; SI units and radians.\n"
         "# scenario file: " + s.source_file.string() + "\n# aircraft file: " + s.aircraft.source_file.string() +
         "\n" + out.c_str() + "\n";
}

}  // namespace flightsim::scenario
