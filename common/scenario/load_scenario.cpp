// SPDX-License-Identifier: MIT
#include "scenario/load_scenario.hpp"

#include <algorithm>
#include <cmath>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <deque>
#include <fstream>
#include <iostream>
#include <optional>
#include <sstream>
#include <string>

#include <yaml-cpp/yaml.h>

#include "scenario/detail/apply_overrides.hpp"
#include "scenario/detail/edit_distance.hpp"
#include "scenario/detail/read_aircraft.hpp"
#include "scenario/detail/read_mission.hpp"
#include "scenario/detail/read_sections.hpp"
#include "scenario/detail/read_viewer.hpp"
#include "scenario/detail/yaml_reader.hpp"

namespace flightsim::scenario {

namespace {

using detail::Field;
using detail::MapReader;
using detail::SourceFile;

// The parsed document, or nullopt. A file that cannot be read sets `read_error` (the caller
// says where it was named); a YAML syntax error is reported at its position in the file.
std::optional<YAML::Node> parse_file(const SourceFile& source, std::string& read_error) {
  std::ifstream in(source.path, std::ios::binary);
  if (!in) {
    read_error = std::strerror(errno);
    return std::nullopt;
  }
  std::ostringstream text;
  text << in.rdbuf();
  try {
    return YAML::Load(text.str());
  } catch (const YAML::ParserException& e) {
    source.report(e.mark, "", "well-formed YAML", e.msg);
  }
  return std::nullopt;
}

// Runs `read` and turns any yaml-cpp exception into an issue at its position.
template <class Read>
void guarded(const SourceFile& source, Read read) {
  try {
    read();
  } catch (const YAML::Exception& e) {
    source.report(e.mark, "", "a readable YAML tree", e.msg);
  }
}

// `aircraft:` is a path relative to the scenario file, or an inline mapping (the resolved
// form written by to_resolved_yaml).
// Whether the file gives top.a.b.c (a map at each level).
bool given(const detail::MapReader& top, std::string_view a, std::string_view b, std::string_view c) {
  const auto f = top.get(a);
  if (!f || !f->node.IsMap()) return false;
  const YAML::Node map = f->node;  // const: a lookup must not add the key to the tree
  const YAML::Node section = map[std::string(b)];
  if (!section || !section.IsMap()) return false;
  const YAML::Node value = section[std::string(c)];
  return static_cast<bool>(value);
}

Aircraft read_aircraft_entry(const Field& field, std::deque<SourceFile>& files) {
  if (field.node.IsMap()) return detail::read_aircraft(field);
  const auto name = detail::read_text(field);
  if (!name) return {};
  const std::filesystem::path file = (field.source->path.parent_path() / *name).lexically_normal();
  files.push_back(SourceFile{file, field.source->diagnostics});
  field.source->diagnostics->note_file(file);
  const SourceFile& source = files.back();
  std::string read_error;
  const auto root = parse_file(source, read_error);
  if (!read_error.empty()) {
    field.report("a readable aircraft file (relative to this scenario)",
                 detail::describe(field.node) + " -> " + file.string() + ": " + read_error);
    return {};
  }
  Aircraft aircraft;
  if (root) guarded(source, [&] { aircraft = detail::read_aircraft(detail::root_field(source, *root)); });
  return aircraft;
}

// Checks that need both files: rotor names used by the control, and law against kind.
void cross_check(const Scenario& s, const detail::ControlRefs& control, const detail::MissionRefs& mission) {
  std::vector<std::string_view> names;
  for (const RotorSpec& rotor : s.aircraft.rotors) names.push_back(rotor.name);
  for (const Field& entry : mission.stop_rotors) {
    const std::string name = entry.node.Scalar();
    if (std::find(names.begin(), names.end(), name) != names.end()) continue;
    const auto near = detail::closest_match(name, names);
    entry.report("a rotor of the aircraft", "'" + name + "'",
                 (near ? "did you mean '" + std::string(*near) + "'? " : std::string{}) +
                     "rotors: " + detail::bracket_list(names));
  }
  // Targets need a law that follows them.
  if (mission.phases && s.control.law == ControlLaw::open_loop) {
    mission.phases->report("a closed-loop control.law (octorotor_pd or tiltrotor) for a mission",
                           "control.law open_loop");
  }
  for (const detail::MapEntry& entry : control.per_rotor) {
    if (std::find(names.begin(), names.end(), entry.key) != names.end()) continue;
    const auto near = detail::closest_match(entry.key, names);
    entry.value.source->report(entry.key_mark, entry.value.path, "a rotor of the aircraft", "'" + entry.key + "'",
                               (near ? "did you mean '" + std::string(*near) + "'? " : std::string{}) +
                                   "rotors: " + detail::bracket_list(names));
  }
  if (!control.law) return;
  const bool mismatch = (s.control.law == ControlLaw::octorotor_pd && s.aircraft.kind != AircraftKind::multicopter) ||
                        (s.control.law == ControlLaw::tiltrotor && s.aircraft.kind != AircraftKind::tiltrotor);
  if (mismatch) {
    control.law->report("a control law for a " + std::string(name_of(s.aircraft.kind)) + " aircraft",
                        detail::describe(control.law->node));
  }
}

void read_scenario(const Field& root, Scenario& s, std::deque<SourceFile>& files, detail::Diagnostics& diagnostics) {
  const MapReader top(root, {"name", "description", "aircraft", "time", "solver", "bus", "initial", "dynamics",
                             "control", "mission", "wind", "output", "viewer", "run"});
  if (!top.valid()) return;
  (void)top.text("name", s.name, true);
  (void)top.text("description", s.description);
  const std::size_t issues_before_aircraft = diagnostics.count();
  if (const auto f = top.need("aircraft")) s.aircraft = read_aircraft_entry(*f, files);
  const bool aircraft_ok = diagnostics.count() == issues_before_aircraft;
  if (const auto f = top.need("time")) detail::read_time(*f, s.time);
  if (const auto f = top.get("solver")) detail::read_solver(*f, s.solver);
  // solver.resolved.blade_pitch, when not given, follows the aircraft: a tiltrotor's law acts
  // through collective and cyclic, so its blades pitch; a multicopter's fixed-pitch propellers
  // do not (and its coaxial pairs leave no room for pitch zones).
  if (!given(top, "solver", "resolved", "blade_pitch")) s.solver.resolved.blade_pitch = s.aircraft.kind == AircraftKind::tiltrotor;
  if (const auto f = top.get("bus")) detail::read_bus(*f, s.bus);
  if (const auto f = top.get("initial")) detail::read_initial(*f, s.initial);
  if (const auto f = top.get("dynamics")) detail::read_dynamics(*f, s.dynamics);
  detail::ControlRefs control;
  if (const auto f = top.get("control")) control = detail::read_control(*f, s.control);
  detail::MissionRefs mission;
  if (const auto f = top.get("mission")) mission = detail::read_mission(*f, s.mission);
  if (const auto f = top.get("wind")) detail::read_wind(*f, s.wind);
  detail::OutputRefs output;
  if (const auto f = top.get("output")) output = detail::read_output(*f, s.output);
  if (aircraft_ok) detail::fill_field_lattice(output, s.aircraft.reference_length_m, s.output);
  if (const auto f = top.get("viewer")) detail::read_viewer(*f, s.viewer);
  if (const auto f = top.get("run")) detail::read_run(*f, s.run, s.time);
  else detail::default_checkpoints(s.run, s.time);
  if (aircraft_ok) cross_check(s, control, mission);
}

}  // namespace

Scenario load_scenario(const std::filesystem::path& file, const LoadOptions& options) {
  detail::Diagnostics diagnostics;
  std::deque<SourceFile> files;  // fields point into it: a deque keeps them valid as it grows
  files.push_back(SourceFile{file, &diagnostics});
  diagnostics.note_file(file);
  const SourceFile& source = files.front();
  Scenario s;
  s.source_file = file;
  std::string read_error;
  auto root = parse_file(source, read_error);
  if (!read_error.empty()) {
    diagnostics.report(Issue{.file = file, .line = 0, .column = 0, .key = "", .expected = "a readable scenario file",
                             .found = read_error, .hint = ""});
  } else if (root) {
    guarded(source, [&] {
      std::vector<detail::Override> overrides = detail::tier_overrides(*root, options.tier, source);
      for (const std::string& set : options.sets) {
        if (auto o = detail::parse_set(set, diagnostics)) overrides.push_back(std::move(*o));
      }
      detail::apply_overrides(*root, overrides, diagnostics);
      read_scenario(detail::root_field(source, *root), s, files, diagnostics);
    });
  }
  if (!diagnostics.empty()) throw ScenarioError(diagnostics.sorted());
  return s;
}

Scenario load_scenario_or_exit(const std::filesystem::path& file, const LoadOptions& options) {
  try {
    return load_scenario(file, options);
  } catch (const ScenarioError& e) {
    std::cerr << e.what() << '\n'
              << e.issues().size() << (e.issues().size() == 1 ? " error" : " errors") << " in scenario "
              << file.string() << '\n';
    std::exit(2);
  }
}

std::int64_t checkpoint_every_steps(const RunConfig& run, const TimeConfig& time) noexcept {
  if (run.checkpoint_every_s <= 0.0 || time.dt_s <= 0.0) return 0;
  return std::max<std::int64_t>(1, std::llround(run.checkpoint_every_s / time.dt_s));
}

}  // namespace flightsim::scenario
