// SPDX-License-Identifier: MIT
#include "scenario/detail/apply_overrides.hpp"

#include <algorithm>
#include <cctype>

namespace flightsim::scenario::detail {

namespace {

std::vector<std::string> split_path(const std::string& key) {
  std::vector<std::string> parts;
  std::string part;
  for (const char c : key) {
    if (c == '.' || c == '[' || c == ']') {
      if (!part.empty()) parts.push_back(part);
      part.clear();
    } else {
      part += c;
    }
  }
  if (!part.empty()) parts.push_back(part);
  return parts;
}

bool is_index(const std::string& part) {
  return !part.empty() && std::all_of(part.begin(), part.end(), [](unsigned char c) { return std::isdigit(c); });
}

Issue override_issue(const Override& o, std::string key, std::string expected, std::string found) {
  return Issue{.file = o.origin, .line = 0, .column = 0, .key = std::move(key), .expected = std::move(expected),
               .found = std::move(found), .hint = ""};
}

// The value as YAML; text that is not valid YAML on its own (a stray ':') is kept as text.
YAML::Node parse_value(const std::string& text) {
  try {
    YAML::Node node = YAML::Load(text);
    if (!node.IsNull() || text.empty()) return node;
  } catch (const YAML::Exception&) {
  }
  return YAML::Node(text);
}

// Writes one override; returns false (after reporting) when its path cannot be followed.
bool apply_one(YAML::Node& root, const Override& o, Diagnostics& diagnostics) {
  const std::vector<std::string> parts = split_path(o.key);
  if (parts.empty()) {
    diagnostics.report(override_issue(o, "", "a dotted key such as solver.ranks", "'" + o.key + "'"));
    return false;
  }
  YAML::Node node = root;
  std::string path;             // the reader's spelling: a.b[1].c
  std::string created;          // the topmost path this override makes or replaces
  for (std::size_t i = 0; i < parts.size(); ++i) {
    const std::string& part = parts[i];
    const bool last = i + 1 == parts.size();
    if (node.IsSequence()) {
      if (!is_index(part) || std::stoul(part) >= node.size()) {
        diagnostics.report(override_issue(o, path, "an index below " + std::to_string(node.size()) + " into " + path,
                                          "'" + part + "'"));
        return false;
      }
      path += "[" + part + "]";
      YAML::Node child = node[std::stoul(part)];
      if (last) {
        node[std::stoul(part)] = parse_value(o.value);
        if (created.empty()) created = path;
      }
      node.reset(child);
      continue;
    }
    if (!node.IsMap() && !node.IsNull()) {
      diagnostics.report(override_issue(o, path, "a mapping at " + path + " to set " + o.key + " in", describe(node)));
      return false;
    }
    path += (path.empty() ? "" : ".") + part;
    if (!node[part]) {
      if (created.empty()) created = path;
      if (!last) node[part] = YAML::Node(YAML::NodeType::Map);
    }
    if (last && o.value.empty()) {  // `key=` removes the key: the file's value no longer applies
      if (node.IsMap()) node.remove(part);
      if (created.empty()) created = path;
      break;
    }
    if (last) {
      node[part] = parse_value(o.value);
      if (created.empty()) created = path;
    }
    YAML::Node child = node[part];
    node.reset(child);
  }
  diagnostics.note_override(created, o.origin);
  return true;
}

}  // namespace

std::optional<Override> parse_set(const std::string& text, Diagnostics& diagnostics) {
  const auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0) {
    diagnostics.report(Issue{.file = "--set " + text, .line = 0, .column = 0, .key = "",
                             .expected = "key.path=value, e.g. solver.ranks=4", .found = "'" + text + "'",
                             .hint = ""});
    return std::nullopt;
  }
  return Override{text.substr(0, eq), text.substr(eq + 1), "--set " + text};
}

std::vector<Override> tier_overrides(YAML::Node& root, const std::string& tier, const SourceFile& source) {
  std::vector<Override> out;
  if (!root.IsMap()) return out;
  const YAML::Node tiers = root["tiers"];
  std::vector<std::string> names;
  if (tiers && tiers.IsMap()) {
    for (const auto& entry : tiers) names.push_back(entry.first.Scalar());
  } else if (tiers) {
    source.report(tiers.Mark(), "tiers", "a mapping of tier names to overrides", describe(tiers));
  }
  if (!tier.empty()) {
    const auto found = std::find(names.begin(), names.end(), tier);
    if (found == names.end()) {
      std::string list;
      for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
      source.report(tiers ? tiers.Mark() : root.Mark(), "tiers", "a tier '" + tier + "' (--tier)",
                    names.empty() ? "no tiers section" : "tiers [" + list + "]");
    } else if (const YAML::Node chosen = tiers[tier]; chosen.IsMap()) {
      for (const auto& entry : chosen) {
        YAML::Emitter value;
        value << YAML::Flow << entry.second;
        const std::string key = entry.first.Scalar();
        out.push_back({key, value.c_str(), "tier " + tier + " of " + source.path.string() + ": " + key});
      }
    } else if (!chosen.IsNull()) {
      source.report(chosen.Mark(), "tiers." + tier, "a mapping of key.path: value", describe(chosen));
    }
  }
  root.remove("tiers");
  return out;
}

void apply_overrides(YAML::Node& root, const std::vector<Override>& overrides, Diagnostics& diagnostics) {
  for (const Override& o : overrides) (void)apply_one(root, o, diagnostics);
}

}  // namespace flightsim::scenario::detail
