// SPDX-License-Identifier: MIT
// Typed, position-aware reading of yaml-cpp nodes. Each reader reports what it expected and
// what it found, at the node's line and column, then returns nullopt, so the loader goes on
// and collects every issue in one pass (STYLE §3.5).
#pragma once

#include <cstdint>
#include <filesystem>
#include <initializer_list>
#include <limits>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "scenario/scenario.hpp"
#include "scenario/scenario_error.hpp"
#include "scenario/scenario_names.hpp"

namespace flightsim::scenario::detail {

// All issues of one load, over every file it reads.
class Diagnostics {
 public:
  // An issue at or below a path that an override wrote names the override, not a line.
  void report(Issue issue);
  void note_override(std::string path, std::string origin) { overrides_.push_back({std::move(path), std::move(origin)}); }
  // Files in the order they are mentioned (the scenario, then its aircraft file).
  void note_file(const std::filesystem::path& file) { files_.push_back(file); }
  [[nodiscard]] bool empty() const noexcept { return issues_.empty(); }
  [[nodiscard]] std::size_t count() const noexcept { return issues_.size(); }
  // Grouped by file (in the order noted), then by position.
  [[nodiscard]] std::vector<Issue> sorted() const;

 private:
  struct WrittenPath {
    std::string path;
    std::string origin;
  };
  std::vector<Issue> issues_;
  std::vector<std::filesystem::path> files_;
  std::vector<WrittenPath> overrides_;
};

struct SourceFile {
  std::filesystem::path path;
  Diagnostics* diagnostics = nullptr;

  void report(const YAML::Mark& at, std::string key, std::string expected, std::string found,
              std::string hint = {}) const;
};

// One value of the tree with what is needed to report on it.
struct Field {
  const SourceFile* source = nullptr;
  YAML::Node node;
  std::string path;   // dotted key path from the file's root
  YAML::Mark mark;    // the value's position; its key's position when the value is empty

  void report(std::string expected, std::string found, std::string hint = {}) const;
  [[nodiscard]] Field element(std::size_t index) const;  // of a sequence
};

// What a node is, for "found ...": 'text', a mapping, a sequence, nothing.
[[nodiscard]] std::string describe(const YAML::Node& node);

// The root of a parsed file.
[[nodiscard]] Field root_field(const SourceFile& source, const YAML::Node& root);

// An allowed interval for a number; the default allows every finite number.
struct Range {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = false;
  bool hi_open = false;

  static Range positive() { return {0.0, std::numeric_limits<double>::infinity(), true, false}; }
  static Range non_negative() { return {0.0, std::numeric_limits<double>::infinity(), false, false}; }
  static Range closed(double lo, double hi) { return {lo, hi, false, false}; }
  static Range half_open(double lo, double hi) { return {lo, hi, false, true}; }

  [[nodiscard]] bool contains(double x) const noexcept;
  [[nodiscard]] std::string text() const;  // "a number > 0", "a number in [0, 1)"
};

[[nodiscard]] std::string format_number(double x);  // shortest text that reads back exactly

[[nodiscard]] std::optional<double> read_number(const Field& field, const Range& range = {});
[[nodiscard]] std::optional<std::int64_t> read_integer(
    const Field& field, std::int64_t lo = std::numeric_limits<std::int64_t>::min(),
    std::int64_t hi = std::numeric_limits<std::int64_t>::max());
[[nodiscard]] std::optional<bool> read_bool(const Field& field);
[[nodiscard]] std::optional<std::string> read_text(const Field& field);
[[nodiscard]] std::optional<Vec3> read_vec3(const Field& field, const Range& range = {});
// The index of the matching choice; otherwise reports the list and a "did you mean".
[[nodiscard]] std::optional<std::size_t> read_choice(const Field& field,
                                                     std::span<const std::string_view> choices);

template <class E>
[[nodiscard]] std::optional<E> read_enum(const Field& field) {
  std::vector<std::string_view> spellings;
  for (const auto& entry : enum_names<E>()) spellings.push_back(entry.name);
  const auto index = read_choice(field, spellings);
  if (!index) return std::nullopt;
  return enum_names<E>()[*index].value;
}

struct MapEntry {
  std::string key;
  YAML::Mark key_mark;
  Field value;
};

// The entries of a mapping, each key once (a repeated key is reported). Reports a
// non-mapping and returns nullopt; an empty value (`key:`) is an empty mapping when
// `empty_ok`.
[[nodiscard]] std::optional<std::vector<MapEntry>> map_entries(const Field& field, bool empty_ok = false);

// A mapping with a declared set of keys (deal.II ParameterAcceptor style). Construction
// reports every key not declared, with a "did you mean" and the valid keys.
class MapReader {
 public:
  MapReader(const Field& field, std::span<const std::string_view> keys, bool empty_ok = false);
  MapReader(const Field& field, std::initializer_list<std::string_view> keys, bool empty_ok = false)
      : MapReader(field, std::span<const std::string_view>(keys.begin(), keys.size()), empty_ok) {}

  [[nodiscard]] bool valid() const noexcept { return valid_; }
  [[nodiscard]] bool has(std::string_view key) const;
  [[nodiscard]] const Field& field() const noexcept { return field_; }
  [[nodiscard]] std::string child_path(std::string_view key) const;

  [[nodiscard]] std::optional<Field> get(std::string_view key) const;
  // Where `key` itself is written (for issues about the key, not its value).
  [[nodiscard]] YAML::Mark key_mark(std::string_view key) const;
  // As get, but a missing key is reported at this mapping's position.
  [[nodiscard]] std::optional<Field> need(std::string_view key) const;
  void report_missing(std::string_view key, std::string_view note = {}) const;
  // At most one of `keys` may be present (exactly one when `required`); the index of it.
  [[nodiscard]] std::optional<std::size_t> one_of(std::initializer_list<std::string_view> keys,
                                                  bool required) const;

  // Shorthands: read `key` into `out` when present (and valid); report it when required
  // and absent. They return whether `out` was set.
  bool number(std::string_view key, double& out, const Range& range = {}, bool required = false) const;
  bool integer(std::string_view key, std::int64_t& out, std::int64_t lo, std::int64_t hi,
               bool required = false) const;
  bool integer(std::string_view key, int& out, int lo, int hi, bool required = false) const;
  bool boolean(std::string_view key, bool& out, bool required = false) const;
  bool text(std::string_view key, std::string& out, bool required = false) const;
  bool vec3(std::string_view key, Vec3& out, const Range& range = {}, bool required = false) const;
  template <class E>
  bool enumeration(std::string_view key, E& out, bool required = false) const {
    const auto f = required ? need(key) : get(key);
    if (!f) return false;
    const auto value = read_enum<E>(*f);
    if (value) out = *value;
    return value.has_value();
  }

 private:
  Field field_;
  std::vector<std::string_view> keys_;
  std::vector<MapEntry> entries_;
  bool valid_ = false;
};

// An angle given as `<base>_deg` or `<base>_rad` (at most one of them), in [lo_deg, hi_deg];
// `out_rad` is left as it is when neither is there.
void read_angle(const MapReader& map, std::string_view deg_key, std::string_view rad_key, double& out_rad,
                double lo_deg, double hi_deg);

}  // namespace flightsim::scenario::detail
