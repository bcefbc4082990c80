// SPDX-License-Identifier: MIT
#include "scenario/detail/yaml_reader.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <map>
#include <numbers>
#include <system_error>

#include "scenario/detail/edit_distance.hpp"

namespace flightsim::scenario::detail {

namespace {

int one_based(int zero_based) { return zero_based < 0 ? 1 : zero_based + 1; }

// A quoted scalar carries the non-specific tag "!": it is text, never a number or bool.
bool is_quoted(const YAML::Node& node) { return node.Tag() == "!"; }

std::string single_quoted(std::string_view text) { return "'" + std::string(text) + "'"; }

}  // namespace

void Diagnostics::report(Issue issue) {
  const bool in_scenario = !files_.empty() && issue.file == files_.front();
  for (auto it = overrides_.rbegin(); in_scenario && it != overrides_.rend(); ++it) {
    const std::string& written = it->path;
    const bool below = issue.key.size() > written.size() && issue.key.compare(0, written.size(), written) == 0 &&
                       (issue.key[written.size()] == '.' || issue.key[written.size()] == '[');
    if (issue.key == written || below) {
      issue.file = it->origin;
      issue.line = 0;
      issue.column = 0;
      break;
    }
  }
  issues_.push_back(std::move(issue));
}

std::vector<Issue> Diagnostics::sorted() const {
  std::map<std::filesystem::path, std::size_t> file_order;
  for (const auto& file : files_) file_order.emplace(file, file_order.size());
  for (const Issue& issue : issues_) file_order.emplace(issue.file, file_order.size());
  std::vector<Issue> out = issues_;
  std::stable_sort(out.begin(), out.end(), [&](const Issue& a, const Issue& b) {
    const auto fa = file_order.at(a.file);
    const auto fb = file_order.at(b.file);
    if (fa != fb) return fa < fb;
    if (a.line != b.line) return a.line < b.line;
    return a.column < b.column;
  });
  return out;
}

void SourceFile::report(const YAML::Mark& at, std::string key, std::string expected, std::string found,
                        std::string hint) const {
  diagnostics->report(Issue{.file = path,
                            .line = one_based(at.line),
                            .column = one_based(at.column),
                            .key = std::move(key),
                            .expected = std::move(expected),
                            .found = std::move(found),
                            .hint = std::move(hint)});
}

void Field::report(std::string expected, std::string found, std::string hint) const {
  source->report(mark, path, std::move(expected), std::move(found), std::move(hint));
}

Field Field::element(std::size_t index) const {
  const YAML::Node& sequence = node;  // const: operator[] must never insert
  const YAML::Node child = sequence[index];
  return Field{source, child, path + "[" + std::to_string(index) + "]", child.IsNull() ? mark : child.Mark()};
}

std::string describe(const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Scalar:
      return is_quoted(node) ? "the text " + single_quoted(node.Scalar()) : single_quoted(node.Scalar());
    case YAML::NodeType::Sequence:
      return "a sequence of " + std::to_string(node.size());
    case YAML::NodeType::Map:
      return "a mapping";
    case YAML::NodeType::Null:
    case YAML::NodeType::Undefined:
      break;
  }
  return "nothing";
}

Field root_field(const SourceFile& source, const YAML::Node& root) {
  YAML::Mark start;  // 0, 0: line 1, column 1
  return Field{&source, root, "", root.IsNull() ? start : root.Mark()};
}

bool Range::contains(double x) const noexcept {
  const bool above = lo_open ? x > lo : x >= lo;
  const bool below = hi_open ? x < hi : x <= hi;
  return above && below;
}

std::string Range::text() const {
  const bool has_lo = std::isfinite(lo);
  const bool has_hi = std::isfinite(hi);
  if (has_lo && has_hi) {
    return "a number in " + std::string(lo_open ? "(" : "[") + format_number(lo) + ", " + format_number(hi) +
           (hi_open ? ")" : "]");
  }
  if (has_lo) return "a number " + std::string(lo_open ? "> " : ">= ") + format_number(lo);
  if (has_hi) return "a number " + std::string(hi_open ? "< " : "<= ") + format_number(hi);
  return "a number";
}

std::string format_number(double x) {
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, x);
  return std::string(buffer, result.ptr);
}

std::optional<double> read_number(const Field& field, const Range& range) {
  double value = 0.0;
  if (!field.node.IsScalar() || is_quoted(field.node) || !YAML::convert<double>::decode(field.node, value)) {
    field.report(range.text(), describe(field.node));
    return std::nullopt;
  }
  if (!std::isfinite(value)) {
    field.report("a finite number", describe(field.node));
    return std::nullopt;
  }
  if (!range.contains(value)) {
    field.report(range.text(), describe(field.node));
    return std::nullopt;
  }
  return value;
}

std::optional<std::int64_t> read_integer(const Field& field, std::int64_t lo, std::int64_t hi) {
  std::string expected = "an integer";
  if (lo != std::numeric_limits<std::int64_t>::min() && hi != std::numeric_limits<std::int64_t>::max()) {
    expected += " in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
  } else if (lo != std::numeric_limits<std::int64_t>::min()) {
    expected += " >= " + std::to_string(lo);
  } else if (hi != std::numeric_limits<std::int64_t>::max()) {
    expected += " <= " + std::to_string(hi);
  }
  std::int64_t value = 0;
  if (!field.node.IsScalar() || is_quoted(field.node) || !YAML::convert<std::int64_t>::decode(field.node, value) ||
      value < lo || value > hi) {
    field.report(expected, describe(field.node));
    return std::nullopt;
  }
  return value;
}

std::optional<bool> read_bool(const Field& field) {
  if (field.node.IsScalar() && !is_quoted(field.node)) {
    const std::string& s = field.node.Scalar();
    if (s == "true" || s == "True" || s == "TRUE") return true;
    if (s == "false" || s == "False" || s == "FALSE") return false;
  }
  field.report("true or false", describe(field.node));
  return std::nullopt;
}

std::optional<std::string> read_text(const Field& field) {
  if (!field.node.IsScalar()) {
    field.report("a text", describe(field.node));
    return std::nullopt;
  }
  return field.node.Scalar();
}

std::optional<Vec3> read_vec3(const Field& field, const Range& range) {
  if (!field.node.IsSequence() || field.node.size() != 3) {
    field.report("a sequence of 3 numbers [x, y, z]", describe(field.node));
    return std::nullopt;
  }
  Vec3 out{};
  bool ok = true;
  for (std::size_t i = 0; i < 3; ++i) {
    const auto value = read_number(field.element(i), range);
    if (value) {
      out[i] = *value;
    } else {
      ok = false;
    }
  }
  if (!ok) return std::nullopt;
  return out;
}

std::optional<std::size_t> read_choice(const Field& field, std::span<const std::string_view> choices) {
  if (field.node.IsScalar()) {
    const std::string& s = field.node.Scalar();
    for (std::size_t i = 0; i < choices.size(); ++i) {
      if (s == choices[i]) return i;
    }
    const auto near = closest_match(s, choices);
    field.report("one of " + bracket_list(choices), describe(field.node),
                 near ? "did you mean '" + std::string(*near) + "'?" : std::string{});
    return std::nullopt;
  }
  field.report("one of " + bracket_list(choices), describe(field.node));
  return std::nullopt;
}

std::optional<std::vector<MapEntry>> map_entries(const Field& field, bool empty_ok) {
  if (empty_ok && field.node.IsNull()) return std::vector<MapEntry>{};
  if (!field.node.IsMap()) {
    field.report("a mapping", describe(field.node));
    return std::nullopt;
  }
  std::vector<MapEntry> entries;
  for (auto it = field.node.begin(); it != field.node.end(); ++it) {
    const YAML::Node key = it->first;
    const YAML::Node value = it->second;
    const std::string prefix = field.path.empty() ? "" : field.path + ".";
    if (!key.IsScalar()) {
      field.source->report(key.Mark(), field.path, "text keys", describe(key));
      continue;
    }
    const std::string& name = key.Scalar();
    const auto previous = std::find_if(entries.begin(), entries.end(), [&](const MapEntry& e) { return e.key == name; });
    if (previous != entries.end()) {
      field.source->report(key.Mark(), prefix + name, "each key once",
                           "it again (first at line " + std::to_string(one_based(previous->key_mark.line)) + ")");
      continue;
    }
    entries.push_back(MapEntry{name, key.Mark(),
                               Field{field.source, value, prefix + name, value.IsNull() ? key.Mark() : value.Mark()}});
  }
  return entries;
}

MapReader::MapReader(const Field& field, std::span<const std::string_view> keys, bool empty_ok)
    : field_(field), keys_(keys.begin(), keys.end()) {
  auto entries = map_entries(field, empty_ok);
  if (!entries) return;
  valid_ = true;
  for (MapEntry& entry : *entries) {
    if (std::find(keys_.begin(), keys_.end(), entry.key) == keys_.end()) {
      const auto near = closest_match(entry.key, keys_);
      std::string hint = near ? "did you mean '" + std::string(*near) + "'? " : std::string{};
      field_.source->report(entry.key_mark, entry.value.path, "a known key", single_quoted(entry.key),
                            hint + "valid keys: " + bracket_list(keys_));
      continue;
    }
    entries_.push_back(std::move(entry));
  }
}

bool MapReader::has(std::string_view key) const {
  return std::any_of(entries_.begin(), entries_.end(), [&](const MapEntry& e) { return e.key == key; });
}

std::string MapReader::child_path(std::string_view key) const {
  return field_.path.empty() ? std::string(key) : field_.path + "." + std::string(key);
}

std::optional<Field> MapReader::get(std::string_view key) const {
  for (const MapEntry& entry : entries_) {
    if (entry.key == key) return entry.value;
  }
  return std::nullopt;
}

YAML::Mark MapReader::key_mark(std::string_view key) const {
  for (const MapEntry& entry : entries_) {
    if (entry.key == key) return entry.key_mark;
  }
  return field_.mark;
}

std::optional<Field> MapReader::need(std::string_view key) const {
  auto field = get(key);
  if (!field && valid_) report_missing(key);
  return field;
}

void MapReader::report_missing(std::string_view key, std::string_view note) const {
  std::string found = "no key " + single_quoted(key) + " in this mapping";
  field_.source->report(field_.mark, child_path(key), "a value (required key)", std::move(found), std::string(note));
}

std::optional<std::size_t> MapReader::one_of(std::initializer_list<std::string_view> keys, bool required) const {
  std::optional<std::size_t> first;
  std::size_t index = 0;
  for (const std::string_view key : keys) {
    if (const auto f = get(key)) {
      if (!first) {
        first = index;
      } else {
        f->source->report(key_mark(key), f->path, "only one of " + bracket_list(keys),
                          single_quoted(*(keys.begin() + static_cast<std::ptrdiff_t>(*first))) + " and " + single_quoted(key));
      }
    }
    ++index;
  }
  if (!first && required && valid_) {
    field_.source->report(field_.mark, field_.path, "exactly one of the keys " + bracket_list(keys), "none of them");
  }
  return first;
}

bool MapReader::number(std::string_view key, double& out, const Range& range, bool required) const {
  const auto f = required ? need(key) : get(key);
  if (!f) return false;
  const auto value = read_number(*f, range);
  if (value) out = *value;
  return value.has_value();
}

bool MapReader::integer(std::string_view key, std::int64_t& out, std::int64_t lo, std::int64_t hi,
                        bool required) const {
  const auto f = required ? need(key) : get(key);
  if (!f) return false;
  const auto value = read_integer(*f, lo, hi);
  if (value) out = *value;
  return value.has_value();
}

bool MapReader::integer(std::string_view key, int& out, int lo, int hi, bool required) const {
  std::int64_t wide = out;
  const bool ok = integer(key, wide, lo, hi, required);
  if (ok) out = static_cast<int>(wide);
  return ok;
}

bool MapReader::boolean(std::string_view key, bool& out, bool required) const {
  const auto f = required ? need(key) : get(key);
  if (!f) return false;
  const auto value = read_bool(*f);
  if (value) out = *value;
  return value.has_value();
}

bool MapReader::text(std::string_view key, std::string& out, bool required) const {
  const auto f = required ? need(key) : get(key);
  if (!f) return false;
  auto value = read_text(*f);
  if (value) out = std::move(*value);
  return value.has_value();
}

bool MapReader::vec3(std::string_view key, Vec3& out, const Range& range, bool required) const {
  const auto f = required ? need(key) : get(key);
  if (!f) return false;
  const auto value = read_vec3(*f, range);
  if (value) out = *value;
  return value.has_value();
}

void read_angle(const MapReader& map, std::string_view deg_key, std::string_view rad_key, double& out_rad,
                double lo_deg, double hi_deg) {
  constexpr double deg = std::numbers::pi / 180.0;
  const auto which = map.one_of({deg_key, rad_key}, false);
  if (!which) return;
  double value = 0.0;
  if (*which == 0) {
    if (map.number(deg_key, value, Range::closed(lo_deg, hi_deg))) out_rad = value * deg;
  } else {
    (void)map.number(rad_key, out_rad, Range::closed(lo_deg * deg, hi_deg * deg));
  }
}

}  // namespace flightsim::scenario::detail
