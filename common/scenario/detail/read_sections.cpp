// SPDX-License-Identifier: MIT
#include "scenario/detail/read_sections.hpp"

#include "scenario/detail/read_mission.hpp"

#include <cmath>
#include <numbers>

namespace flightsim::scenario::detail {

namespace {

constexpr double deg = std::numbers::pi / 180.0;
constexpr double two_pi = 2.0 * std::numbers::pi;

// km/h → m/s as v · 1000 / 3600: exact for whole multiples of 3.6 km/h (36 km/h = 10 m/s).
constexpr double km_h_to_m_s(double v) { return v * 1000.0 / 3600.0; }

Vec3 scaled(const Vec3& v, double factor) { return {v[0] * factor, v[1] * factor, v[2] * factor}; }

// A vector given as `<si_key>` or as `<alt_key>` in another unit (converted by `convert`).
template <class Convert>
void read_vec3_in_units(const MapReader& map, std::string_view si_key, std::string_view alt_key, Vec3& out,
                        Convert convert) {
  const auto which = map.one_of({si_key, alt_key}, false);
  if (!which) return;
  if (*which == 0) {
    (void)map.vec3(si_key, out);
  } else {
    Vec3 v{};
    if (map.vec3(alt_key, v)) out = {convert(v[0]), convert(v[1]), convert(v[2])};
  }
}

// The unit vector of heading ψ; exact at multiples of 90° (cos 90° is not 0 in floating point).
Vec3 heading_direction(double heading_deg) {
  const double quarter_turns = heading_deg / 90.0;
  if (quarter_turns == std::round(quarter_turns)) {
    constexpr Vec3 axes[4] = {{1.0, 0.0, 0.0}, {0.0, 0.0, -1.0}, {-1.0, 0.0, 0.0}, {0.0, 0.0, 1.0}};
    const auto k = static_cast<long>(std::round(quarter_turns));
    return axes[((k % 4) + 4) % 4];
  }
  const double psi = heading_deg * deg;
  return {std::cos(psi), 0.0, -std::sin(psi)};
}

}  // namespace

void read_time(const Field& field, TimeConfig& time) {
  const MapReader map(field, {"dt_s", "steps", "duration_s"});
  const bool have_dt = map.number("dt_s", time.dt_s, Range::positive(), true);
  const auto which = map.one_of({"steps", "duration_s"}, true);
  if (!which) return;
  if (*which == 0) {
    (void)map.integer("steps", time.steps, 1, std::numeric_limits<std::int64_t>::max());
    return;
  }
  double duration = 0.0;
  if (!map.number("duration_s", duration, Range::positive()) || !have_dt) return;
  // The run ends on a step: duration must be a whole number of steps (to 1e-9 relative).
  const double steps = duration / time.dt_s;
  const double whole = std::round(steps);
  if (whole < 1.0 || std::abs(steps - whole) > 1e-9 * whole) {
    map.get("duration_s")->report("a whole multiple of time.dt_s (" + format_number(time.dt_s) + ")",
                                  describe(map.get("duration_s")->node) + " = " + format_number(steps) + " steps");
    return;
  }
  time.steps = static_cast<std::int64_t>(whole);
}

void read_solver(const Field& field, SolverConfig& solver) {
  const MapReader map(field, {"model", "ranks", "rotor_model", "fixture", "euler", "actuator_disk", "resolved"});
  (void)map.enumeration("model", solver.model);
  (void)map.integer("ranks", solver.ranks, 1, 1 << 20);
  (void)map.enumeration("rotor_model", solver.rotor_model);
  if (const auto f = map.get("fixture")) {
    const MapReader fixture(*f, {"force_body_n", "moment_body_nm", "rotor_thrust"});
    (void)fixture.vec3("force_body_n", solver.fixture.force_body_n);
    (void)fixture.vec3("moment_body_nm", solver.fixture.moment_body_nm);
    (void)fixture.boolean("rotor_thrust", solver.fixture.rotor_thrust);
  }
  if (const auto f = map.get("euler")) {
    const MapReader euler(*f, {"mesh_file", "mesh_preset", "reconstruction", "gradients", "limiter", "limiter_k", "inner",
                                "cfl", "max_inner", "tolerance", "multigrid_levels", "krylov_vectors", "output_every"});
    (void)euler.enumeration("reconstruction", solver.euler.reconstruction);
    (void)euler.enumeration("gradients", solver.euler.gradients);
    (void)euler.enumeration("limiter", solver.euler.limiter);
    (void)euler.number("limiter_k", solver.euler.limiter_k, Range::positive());
    std::string mesh;
    if (euler.text("mesh_file", mesh) && !mesh.empty()) {
      std::filesystem::path p(mesh);
      if (p.is_relative() && f->source) p = std::filesystem::absolute(f->source->path).parent_path() / p;
      solver.euler.mesh_file = p.lexically_normal();
    }
    (void)euler.enumeration("inner", solver.euler.dual_time.inner);
    if (solver.euler.dual_time.inner != solver::InnerScheme::rk2)  // rk2's CFL would throw LU-SGS's gain away
      solver.euler.dual_time.cfl = solver::DualTimeParams::lusgs_default_cfl;
    (void)euler.number("cfl", solver.euler.dual_time.cfl, Range::positive());
    (void)euler.integer("max_inner", solver.euler.dual_time.max_inner, 1, 100000);
    (void)euler.number("tolerance", solver.euler.dual_time.tolerance, Range::positive());
    // Three levels at most: a fourth would have some dozens of cells on the demo's mesh.
    if (euler.integer("multigrid_levels", solver.euler.dual_time.multigrid_levels, 0, 3) &&
        solver.euler.dual_time.multigrid_levels > 0 && solver.euler.dual_time.inner != solver::InnerScheme::lusgs)
      euler.get("multigrid_levels")->report("0 unless inner is lusgs (the correction is LU-SGS's)",
                                            std::to_string(solver.euler.dual_time.multigrid_levels));
    (void)euler.integer("krylov_vectors", solver.euler.dual_time.krylov_vectors, 1, 200);
    (void)euler.integer("output_every", solver.euler.output_every, 0, 1 << 30);
    if (euler.text("mesh_preset", solver.euler.mesh_preset) && solver.euler.mesh_preset != "coarse" &&
        solver.euler.mesh_preset != "medium" && solver.euler.mesh_preset != "fine")
      euler.get("mesh_preset")->report("one of coarse, medium, fine", "\"" + solver.euler.mesh_preset + "\"");
    else if (!solver.euler.mesh_file.empty() && !solver.euler.mesh_preset.empty())
      euler.get("mesh_preset")->report("mesh_file or mesh_preset, not both", "both");
  }
  if (const auto f = map.get("actuator_disk")) {
    const MapReader disk(*f, {"radial_stations", "azimuthal_stations", "thickness_m", "tip_loss"});
    (void)disk.integer("radial_stations", solver.actuator_disk.radial_stations, 0, 1000);
    (void)disk.integer("azimuthal_stations", solver.actuator_disk.azimuthal_stations, 0, 10000);
    (void)disk.number("thickness_m", solver.actuator_disk.thickness_m, Range::closed(0.0, 1e6));
    (void)disk.boolean("tip_loss", solver.actuator_disk.tip_loss);
  }
  if (const auto f = map.get("resolved")) {
    const MapReader resolved(*f, {"turn_per_substep_deg", "substeps", "conservative", "blade_pitch"});
    (void)resolved.number("turn_per_substep_deg", solver.resolved.turn_per_substep_deg, Range::closed(0.01, 90.0));
    (void)resolved.integer("substeps", solver.resolved.substeps, 0, 100000);
    (void)resolved.boolean("conservative", solver.resolved.conservative);
    (void)resolved.boolean("blade_pitch", solver.resolved.blade_pitch);
  }
}

void read_bus(const Field& field, BusConfig& bus) {
  const MapReader map(field, {"domain_id", "peer_timeout_s", "startup_timeout_s", "security"});
  (void)map.integer("domain_id", bus.domain_id, 0, 232);  // the RTPS port mapping's range
  (void)map.number("peer_timeout_s", bus.peer_timeout_s, Range::positive());
  (void)map.number("startup_timeout_s", bus.startup_timeout_s, Range::positive());
  std::string dir;
  if (map.text("security", dir) && !dir.empty()) {
    std::filesystem::path p(dir);
    if (p.is_relative() && field.source) p = std::filesystem::absolute(field.source->path).parent_path() / p;
    bus.security = p.lexically_normal();
    for (const char* part : {"ca.pem", "governance.smime", "permissions.smime", "identities"}) {
      if (!std::filesystem::exists(bus.security / part)) {
        map.get("security")->report("a DDS Security folder holding ca.pem, governance.smime, permissions.smime and "
                                    "identities/ (scripts/make_test_pki.sh makes one)",
                                    "no " + (bus.security / part).string());
        break;
      }
    }
  }
}

void read_run(const Field& field, RunConfig& run, const TimeConfig& time) {
  const MapReader map(field, {"checkpoint_every_s", "restarts"});
  if (!map.number("checkpoint_every_s", run.checkpoint_every_s, Range::non_negative())) default_checkpoints(run, time);
  (void)map.integer("restarts", run.restarts, 0, 1000);
}

void default_checkpoints(RunConfig& run, const TimeConfig& time) {
  run.checkpoint_every_s = time.steps >= 200 ? static_cast<double>((time.steps + 9) / 10) * time.dt_s : 0.0;
}

void read_initial(const Field& field, InitialState& initial) {
  const MapReader map(field, {"position_m", "velocity_m_s", "velocity_km_h", "attitude_deg", "attitude_rad",
                              "body_rates_rad_s", "body_rates_deg_s"});
  (void)map.vec3("position_m", initial.position_m);
  read_vec3_in_units(map, "velocity_m_s", "velocity_km_h", initial.velocity_m_s, km_h_to_m_s);
  read_vec3_in_units(map, "body_rates_rad_s", "body_rates_deg_s", initial.body_rates_rad_s,
                     [](double v) { return v * deg; });
  // Angles beyond one turn are almost surely degrees written as radians (or a typo).
  if (const auto which = map.one_of({"attitude_deg", "attitude_rad"}, false)) {
    const bool in_deg = *which == 0;
    const MapReader attitude(*map.get(in_deg ? "attitude_deg" : "attitude_rad"), {"roll", "yaw", "pitch"});
    const Range turn = in_deg ? Range::closed(-360.0, 360.0) : Range::closed(-two_pi, two_pi);
    const double factor = in_deg ? deg : 1.0;
    double value = 0.0;
    if (attitude.number("roll", value, turn)) initial.roll_rad = value * factor;
    if (attitude.number("yaw", value, turn)) initial.yaw_rad = value * factor;
    if (attitude.number("pitch", value, turn)) initial.pitch_rad = value * factor;
  }
}

void read_dynamics(const Field& field, DynamicsConfig& dynamics) {
  const MapReader map(field, {"gravity_m_s2", "dofs"});
  (void)map.number("gravity_m_s2", dynamics.gravity_m_s2, Range::non_negative());
  if (const auto f = map.get("dofs")) {
    const MapReader dofs(*f, {"x", "y", "z", "roll", "yaw", "pitch"});
    constexpr std::string_view keys[6] = {"x", "y", "z", "roll", "yaw", "pitch"};
    for (std::size_t k = 0; k < 6; ++k) {
      if (!dofs.enumeration(keys[k], dynamics.dofs[k]) || dynamics.dofs[k] != DofMode::prescribed) continue;
      // A prescribed rate belongs to a mission phase (mission.phases[i].prescribed).
      dofs.get(keys[k])->report("one of [free, fixed]", "'prescribed'", "prescribed only in mission phases");
      dynamics.dofs[k] = DofMode::free;
    }
  }
}

ControlRefs read_control(const Field& field, ControlConfig& control) {
  const MapReader map(field, {"law", "rpm_min", "rpm_max", "rpm_limited", "open_loop", "octorotor_pd", "tiltrotor"});
  ControlRefs refs;
  if (map.enumeration("law", control.law)) refs.law = map.get("law");
  (void)map.number("rpm_min", control.rpm_min);
  if (map.number("rpm_max", control.rpm_max) && control.rpm_max <= control.rpm_min) {
    map.get("rpm_max")->report("a number > rpm_min (" + format_number(control.rpm_min) + ")",
                               describe(map.get("rpm_max")->node));
  }
  (void)map.boolean("rpm_limited", control.rpm_limited);
  // A closed-loop law needs its gains: there are no defaults that fit every aircraft.
  if (const auto pd = control.law == ControlLaw::octorotor_pd ? map.need("octorotor_pd") : map.get("octorotor_pd")) {
    read_octorotor_pd(*pd, control.octorotor_pd);
  }
  if (const auto tilt = control.law == ControlLaw::tiltrotor ? map.need("tiltrotor") : map.get("tiltrotor")) {
    read_tiltrotor(*tilt, control.tiltrotor);
  }
  const auto f = map.get("open_loop");
  if (!f) return refs;
  const MapReader open_loop(*f, {"rpm", "rpm_per_rotor", "tilt_deg", "tilt_rad"});
  // With limits on, an open-loop command outside them could never be obeyed.
  const bool limits_ok = control.rpm_min < control.rpm_max;  // else already reported
  const Range rpm_range = control.rpm_limited && limits_ok ? Range::closed(control.rpm_min, control.rpm_max) : Range{};
  (void)open_loop.number("rpm", control.open_loop.rpm, rpm_range);
  read_angle(open_loop, "tilt_deg", "tilt_rad", control.open_loop.tilt_rad, -120.0, 120.0);
  if (const auto table = open_loop.get("rpm_per_rotor")) {
    if (auto entries = map_entries(*table, true)) {
      for (MapEntry& entry : *entries) {
        if (const auto rpm = read_number(entry.value, rpm_range)) control.open_loop.rpm_per_rotor[entry.key] = *rpm;
        refs.per_rotor.push_back(std::move(entry));
      }
    }
  }
  return refs;
}

void read_wind(const Field& field, WindConfig& wind) {
  const MapReader map(field, {"velocity_m_s", "velocity_km_h", "speed_m_s", "speed_km_h", "from_heading_deg"});
  const auto which = map.one_of({"velocity_m_s", "velocity_km_h", "speed_m_s", "speed_km_h"}, false);
  const bool by_speed = which && *which >= 2;
  if (!by_speed) {
    if (const auto heading = map.get("from_heading_deg")) {
      heading->source->report(map.key_mark("from_heading_deg"), heading->path,
                              "from_heading_deg only with speed_m_s or speed_km_h", "it with a velocity vector");
    }
  }
  if (!which) return;
  switch (*which) {
    case 0:
      (void)map.vec3("velocity_m_s", wind.velocity_m_s);
      return;
    case 1: {
      Vec3 v{};
      if (map.vec3("velocity_km_h", v)) wind.velocity_m_s = {km_h_to_m_s(v[0]), km_h_to_m_s(v[1]), km_h_to_m_s(v[2])};
      return;
    }
    default:
      break;
  }
  double speed = 0.0;
  const bool have_speed = *which == 2 ? map.number("speed_m_s", speed, Range::non_negative())
                                      : map.number("speed_km_h", speed, Range::non_negative());
  if (*which == 3) speed = km_h_to_m_s(speed);
  double heading_deg = 0.0;
  const bool have_heading = map.number("from_heading_deg", heading_deg, Range::closed(-360.0, 360.0), true);
  if (!have_speed || !have_heading) return;
  // Heading ψ as the yaw angle (about +y, right-handed): ψ = 0 looks along +x, ψ = 90° along
  // -z. Wind from heading ψ blows the opposite way: v = -speed (cos ψ, 0, -sin ψ).
  wind.velocity_m_s = scaled(heading_direction(heading_deg), -speed);
  for (std::size_t c = 0; c < 3; ++c) wind.velocity_m_s[c] += 0.0;  // -0 → +0, for a tidy resolved file
}

OutputRefs read_output(const Field& field, OutputConfig& output) {
  const MapReader map(field, {"record", "video", "log_level", "field_every", "field_dims", "field_origin_m",
                              "field_spacing_m", "field_planes", "foxglove_port"});
  if (const auto f = map.get("field_planes")) {
    if (!f->node.IsSequence()) {
      f->report("a sequence of {normal: x | y | z, offset_m, dims: [n1, n2]}", describe(f->node));
    } else {
      for (std::size_t i = 0; i < f->node.size(); ++i) {
        const MapReader plane(f->element(i), {"normal", "offset_m", "dims"});
        FieldPlane fp;
        std::string normal;
        if (plane.text("normal", normal, true)) {
          if (normal == "x" || normal == "y" || normal == "z") fp.normal_axis = normal[0] - 'x';
          else plane.get("normal")->report("one of x, y, z", "'" + normal + "'");
        }
        (void)plane.number("offset_m", fp.offset_m, {}, true);
        if (const auto d = plane.get("dims")) {
          bool ok = d->node.IsSequence() && d->node.size() == 2;
          for (std::size_t k = 0; ok && k < 2; ++k) {
            try {
              const int n = d->node[k].as<int>();
              ok = n >= 2 && n <= 4096;
              fp.dims[k] = n;
            } catch (const YAML::Exception&) {
              ok = false;
            }
          }
          if (!ok) d->report("two whole numbers from 2 to 4096", describe(d->node));
        }
        output.field_planes.push_back(fp);
      }
    }
  }
  OutputRefs given;
  given.origin_given = map.vec3("field_origin_m", output.field_origin_m);
  given.spacing_given = map.vec3("field_spacing_m", output.field_spacing_m, Range::positive());
  (void)map.integer("field_every", output.field_every, 0, 1 << 30);
  if (const auto f = map.get("field_dims")) {
    Vec3 d{};  // read as numbers, checked whole below
    if (map.vec3("field_dims", d)) {
      for (int a = 0; a < 3; ++a) {
        if (d[a] < 2 || d[a] > 1024 || d[a] != std::floor(d[a])) {
          std::string found = "[";  // appended, not "[" + ...: GCC 12 warns (-Wrestrict) on that
          found += format_number(d[0]) + ", " + format_number(d[1]) + ", " + format_number(d[2]) + "]";
          f->report("three whole numbers from 2 to 1024", found);
          break;
        }
        output.field_dims[a] = static_cast<int>(d[a]);
      }
    }
  }
  (void)map.boolean("record", output.record);
  (void)map.boolean("video", output.video);
  (void)map.integer("foxglove_port", output.foxglove_port, 0, 65535);
  (void)map.enumeration("log_level", output.log_level);
  return given;
}

void fill_field_lattice(const OutputRefs& given, double reference_length_m, OutputConfig& output) {
  const double side = 1.5 * reference_length_m;
  for (int a = 0; a < 3; ++a) {
    if (!given.spacing_given) output.field_spacing_m[a] = side / (output.field_dims[a] - 1);
    if (!given.origin_given) output.field_origin_m[a] = (a == 1 ? -1.0 : -0.75) * reference_length_m;
  }
}

}  // namespace flightsim::scenario::detail
