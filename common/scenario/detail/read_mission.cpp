// SPDX-License-Identifier: MIT
#include "scenario/detail/read_mission.hpp"

#include <algorithm>
#include <numbers>
#include <optional>
#include <string>

namespace flightsim::scenario::detail {

namespace {

constexpr double deg = std::numbers::pi / 180.0;
constexpr double speed_of_sound_m_s = 340.29;  // c∞ of DESIGN §4, the references' descent-rate unit
constexpr double km_h = 1000.0 / 3600.0;

constexpr std::string_view dof_keys[6] = {"x", "y", "z", "roll", "yaw", "pitch"};

// `{kp: .., kd: .., ki: ..}`: kp and kd required (0 is a valid gain, silence is not).
void read_gains(const MapReader& parent, std::string_view key, PdGains& gains) {
  const auto f = parent.need(key);
  if (!f) return;
  const MapReader map(*f, {"kp", "kd", "ki"});
  (void)map.number("kp", gains.kp, Range::non_negative(), true);
  (void)map.number("kd", gains.kd, Range::non_negative(), true);
  (void)map.number("ki", gains.ki, Range::non_negative());
}

// A speed as `<base>_m_s` or `<base>_km_h` (non-negative).
bool read_speed(const MapReader& map, std::string_view m_s_key, std::string_view km_h_key, double& out_m_s,
                bool required) {
  const auto which = map.one_of({m_s_key, km_h_key}, required);
  if (!which) return false;
  double value = 0.0;
  if (*which == 0) return map.number(m_s_key, out_m_s, Range::non_negative());
  if (!map.number(km_h_key, value, Range::non_negative())) return false;
  out_m_s = value * km_h;
  return true;
}

void read_stable(const Field& field, StableCondition& stable) {
  const MapReader map(field, {"hold_s", "attitude_deg", "attitude_rad", "rate_deg_s", "rate_rad_s", "altitude_m",
                              "vertical_speed_m_s"},
                      true);
  (void)map.number("hold_s", stable.hold_s, Range::non_negative());
  read_angle(map, "attitude_deg", "attitude_rad", stable.attitude_rad, 0.0, 90.0);
  read_angle(map, "rate_deg_s", "rate_rad_s", stable.rate_rad_s, 0.0, 3600.0);
  (void)map.number("altitude_m", stable.altitude_m, Range::positive());
  (void)map.number("vertical_speed_m_s", stable.vertical_speed_m_s, Range::positive());
}

void read_until(const Field& field, PhaseKind kind, PhaseUntil& until) {
  const MapReader map(field, {"after_s", "at_s", "stable", "lift_balanced", "speed_within_km_h", "speed_within_m_s",
                              "yaw_beyond_deg", "yaw_beyond_rad"});
  const auto which =
      map.one_of({"after_s", "at_s", "stable", "lift_balanced", "speed_within_km_h", "speed_within_m_s",
                  "yaw_beyond_deg", "yaw_beyond_rad"},
                 true);
  if (!which) return;
  switch (*which) {
    case 0:
      if (map.number("after_s", until.value, Range::non_negative())) until.kind = PhaseEnd::after_s;
      return;
    case 1:
      if (map.number("at_s", until.value, Range::non_negative())) until.kind = PhaseEnd::at_s;
      return;
    case 2:
      until.kind = PhaseEnd::stable;
      read_stable(*map.get("stable"), until.stable);
      return;
    case 3: {
      const Field f = *map.get("lift_balanced");
      if (kind != PhaseKind::captive_trim) {
        f.source->report(map.key_mark("lift_balanced"), f.path, "lift_balanced only in a captive_trim phase",
                         "it in a " + std::string(name_of(kind)) + " phase");
        return;
      }
      const MapReader lift(f, {"tolerance", "hold_s"}, true);
      until.kind = PhaseEnd::lift_balanced;
      until.value = 0.005;
      (void)lift.number("tolerance", until.value, Range::positive());
      (void)lift.number("hold_s", until.hold_s, Range::non_negative());
      return;
    }
    case 4:
    case 5:
      if (read_speed(map, "speed_within_m_s", "speed_within_km_h", until.value, false)) {
        until.kind = PhaseEnd::speed_reached;
      }
      return;
    default:  // yaw_beyond_deg or yaw_beyond_rad
      until.kind = PhaseEnd::yaw_beyond;
      read_angle(map, "yaw_beyond_deg", "yaw_beyond_rad", until.value, 0.0, 180.0);
      return;
  }
}

// Which target keys each kind reads; a key given to another kind is reported, so that a
// target that would be silently ignored cannot be written.
struct KindKeys {
  std::string_view key;
  std::initializer_list<PhaseKind> kinds;
};
const KindKeys kind_keys[] = {
    {"trim_by", {PhaseKind::captive_trim}},
    {"trim_rate_per_s", {PhaseKind::captive_trim}},
    {"spin_up_s", {PhaseKind::captive_trim}},
    {"altitude_m", {PhaseKind::hover, PhaseKind::forward, PhaseKind::turn}},
    {"descent_rate_m_s", {PhaseKind::descent}},
    {"descent_rate_mach", {PhaseKind::descent}},
    {"speed_m_s", {PhaseKind::forward, PhaseKind::turn}},
    {"speed_km_h", {PhaseKind::forward, PhaseKind::turn}},
    {"turn_mode", {PhaseKind::turn}},
    {"turn_yaw", {PhaseKind::turn}},
};

void check_kind_keys(const MapReader& map, PhaseKind kind) {
  for (const KindKeys& entry : kind_keys) {
    if (!map.has(entry.key)) continue;
    if (std::find(entry.kinds.begin(), entry.kinds.end(), kind) != entry.kinds.end()) continue;
    std::string users;
    for (const PhaseKind k : entry.kinds) users += (users.empty() ? "" : ", ") + std::string(name_of(k));
    const Field f = *map.get(entry.key);
    std::string expected = "a key of a ";
    expected.append(name_of(kind)).append(" phase");
    std::string found = "'";
    found.append(entry.key).append("'");
    f.source->report(map.key_mark(entry.key), f.path, std::move(expected), std::move(found), "used by: " + users);
  }
}

void read_phase(const Field& field, MissionPhase& phase, MissionRefs& refs) {
  const MapReader map(field, {"name", "kind", "dofs", "prescribed", "stop_rotors", "altitude_m", "attitude_deg",
                              "attitude_rad", "descent_rate_m_s", "descent_rate_mach", "speed_m_s", "speed_km_h",
                              "turn_mode", "turn_yaw", "trim_by", "trim_rate_per_s", "spin_up_s", "until"});
  if (!map.valid()) return;
  (void)map.text("name", phase.name, true);
  (void)map.enumeration("kind", phase.kind, true);
  check_kind_keys(map, phase.kind);
  if (phase.kind == PhaseKind::captive_trim) phase.dofs.fill(DofMode::fixed);
  if (const auto f = map.get("dofs")) {
    const MapReader dofs(*f, {"x", "y", "z", "roll", "yaw", "pitch"});
    for (std::size_t k = 0; k < 6; ++k) (void)dofs.enumeration(dof_keys[k], phase.dofs[k]);
  }
  // Every prescribed DOF has a rate, and only those.
  std::optional<MapReader> rates;
  if (const auto f = map.get("prescribed")) rates.emplace(*f, dof_keys);
  for (std::size_t k = 0; k < 6; ++k) {
    const bool prescribed = phase.dofs[k] == DofMode::prescribed;
    if (rates && rates->has(dof_keys[k])) {
      if (!prescribed) {
        const Field f = *rates->get(dof_keys[k]);
        f.source->report(rates->key_mark(dof_keys[k]), f.path, "a rate only for a DOF that dofs marks prescribed",
                         "a rate for '" + std::string(dof_keys[k]) + "'");
      } else {
        (void)rates->number(dof_keys[k], phase.prescribed[k]);
      }
    } else if (prescribed) {
      map.report_missing("prescribed." + std::string(dof_keys[k]), "dofs marks it prescribed (m/s or rad/s)");
    }
  }
  if (const auto f = map.get("stop_rotors")) {
    if (!f->node.IsSequence()) {
      f->report("a sequence of rotor names", describe(f->node));
    } else {
      for (std::size_t i = 0; i < f->node.size(); ++i) {
        const Field entry = f->element(i);
        if (const auto name = read_text(entry)) {
          phase.stop_rotors.push_back(*name);
          refs.stop_rotors.push_back(entry);
        }
      }
    }
  }
  phase.has_altitude = map.number("altitude_m", phase.altitude_m);
  if (const auto which = map.one_of({"attitude_deg", "attitude_rad"}, false)) {
    const bool in_deg = *which == 0;
    const MapReader attitude(*map.get(in_deg ? "attitude_deg" : "attitude_rad"), {"roll", "yaw", "pitch"});
    // Roll and pitch within ±90° (beyond, the Euler angles turn over); yaw within one turn.
    const double f = in_deg ? deg : 1.0;
    const double right = in_deg ? 90.0 : std::numbers::pi / 2.0;
    const double turn = in_deg ? 180.0 : std::numbers::pi;
    double value = 0.0;
    if (attitude.number("roll", value, Range::closed(-right, right))) phase.roll_rad = value * f;
    if (attitude.number("yaw", value, Range::closed(-turn, turn))) phase.yaw_rad = value * f;
    if (attitude.number("pitch", value, Range::closed(-right, right))) phase.pitch_rad = value * f;
  }
  if (phase.kind == PhaseKind::descent) {
    if (const auto which = map.one_of({"descent_rate_m_s", "descent_rate_mach"}, true)) {
      double value = 0.0;
      if (*which == 0) {
        (void)map.number("descent_rate_m_s", phase.descent_rate_m_s);
      } else if (map.number("descent_rate_mach", value, Range::closed(-1.0, 1.0))) {
        phase.descent_rate_m_s = value * speed_of_sound_m_s;
      }
    }
  }
  (void)map.enumeration("turn_mode", phase.turn_mode);
  (void)map.enumeration("turn_yaw", phase.turn_yaw);
  const bool needs_speed =
      phase.kind == PhaseKind::forward || (phase.kind == PhaseKind::turn && phase.turn_mode == TurnMode::constant_speed);
  (void)read_speed(map, "speed_m_s", "speed_km_h", phase.speed_m_s, needs_speed);
  (void)map.enumeration("trim_by", phase.trim_by);
  (void)map.number("trim_rate_per_s", phase.trim_rate_per_s, Range::positive());
  (void)map.number("spin_up_s", phase.spin_up_s, Range::closed(0.0, 1e6));
  if (const auto f = map.get("until")) read_until(*f, phase.kind, phase.until);
}

}  // namespace

void read_octorotor_pd(const Field& field, OctorotorPdConfig& pd) {
  const MapReader map(field, {"allocation", "trim_rpm", "roll", "pitch", "yaw", "altitude", "climb_rate", "speed"});
  if (!map.valid()) return;
  (void)map.enumeration("allocation", pd.allocation);
  (void)map.number("trim_rpm", pd.trim_rpm, Range::non_negative());
  read_gains(map, "roll", pd.roll);
  read_gains(map, "pitch", pd.pitch);
  read_gains(map, "yaw", pd.yaw);
  read_gains(map, "altitude", pd.altitude);
  read_gains(map, "climb_rate", pd.climb_rate);
  read_gains(map, "speed", pd.speed);
}

void read_tiltrotor(const Field& field, TiltrotorConfig& tilt) {
  const MapReader map(field, {"collective_min_deg", "collective_max_deg", "collective_min_rad", "collective_max_rad",
                              "cyclic_max_deg", "cyclic_max_rad", "descent_rate", "altitude", "roll", "pitch", "yaw"});
  if (!map.valid()) return;
  read_angle(map, "collective_min_deg", "collective_min_rad", tilt.collective_min_rad, -90.0, 90.0);
  read_angle(map, "collective_max_deg", "collective_max_rad", tilt.collective_max_rad, -90.0, 90.0);
  if (tilt.collective_max_rad <= tilt.collective_min_rad) {
    map.field().report("collective_max above collective_min", "a range no wider than nothing");
  }
  read_angle(map, "cyclic_max_deg", "cyclic_max_rad", tilt.cyclic_max_rad, 0.0, 45.0);
  read_gains(map, "descent_rate", tilt.descent_rate);
  read_gains(map, "altitude", tilt.altitude);
  read_gains(map, "roll", tilt.roll);
  read_gains(map, "pitch", tilt.pitch);
  read_gains(map, "yaw", tilt.yaw);
}

MissionRefs read_mission(const Field& field, MissionConfig& mission) {
  MissionRefs refs;
  const MapReader map(field, {"phases"});
  const auto phases = map.need("phases");
  if (!phases) return refs;
  if (!phases->node.IsSequence() || phases->node.size() == 0) {
    phases->report("a sequence of at least one phase", describe(phases->node));
    return refs;
  }
  refs.phases = phases;
  const std::size_t count = phases->node.size();
  for (std::size_t i = 0; i < count; ++i) {
    const Field f = phases->element(i);
    MissionPhase phase;
    read_phase(f, phase, refs);
    // Each phase but the last ends on a condition; the last one runs to the end of the flight.
    if (f.node.IsMap()) {
      const bool has_until = f.node["until"].IsDefined();
      if (i + 1 < count && !has_until) {
        f.report("an 'until:' end condition (only the last phase runs to the end)", "a phase without one");
      } else if (i + 1 == count && has_until) {
        f.report("no 'until:' on the last phase (no phase follows it)", "an end condition");
      }
    }
    const auto same = std::find_if(mission.phases.begin(), mission.phases.end(),
                                   [&](const MissionPhase& p) { return !phase.name.empty() && p.name == phase.name; });
    if (same != mission.phases.end()) f.report("a phase name used once", "'" + phase.name + "' again");
    mission.phases.push_back(std::move(phase));
  }
  return refs;
}

}  // namespace flightsim::scenario::detail
