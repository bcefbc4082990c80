// SPDX-License-Identifier: MIT
#include "study_plan.hpp"

#include <fnmatch.h>

#include <algorithm>
#include <fstream>
#include <regex>
#include <sstream>
#include <stdexcept>

namespace flightsim::launcher {
namespace fs = std::filesystem;

const std::vector<std::string>& study_names() {
  static const std::vector<std::string> names = {"000", "001", "003"};
  return names;
}

std::vector<StudyCase> study_cases(const fs::path& studies_dir, const std::string& study, const std::string& glob) {
  const auto& names = study_names();
  if (std::find(names.begin(), names.end(), study) == names.end()) {
    std::string list;
    for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
    throw std::invalid_argument("unknown study '" + study + "'; the studies are " + list + " and all");
  }
  std::vector<StudyCase> all;
  for (const auto& entry : fs::directory_iterator(studies_dir)) {
    const fs::path& file = entry.path();
    if (file.extension() != ".yaml" || !file.stem().string().starts_with(study + "_")) continue;
    all.push_back({file.stem().string(), file});
  }
  std::sort(all.begin(), all.end(), [](const StudyCase& a, const StudyCase& b) { return a.name < b.name; });
  if (all.empty()) throw std::invalid_argument("study " + study + ": no case files " + study + "_*.yaml in " +
                                               studies_dir.string());
  std::vector<StudyCase> chosen;
  for (const auto& c : all) {
    if (glob.empty() || ::fnmatch(glob.c_str(), c.name.c_str(), 0) == 0) chosen.push_back(c);
  }
  if (chosen.empty()) {
    std::string list;
    for (const auto& c : all) list += "\n  " + c.name;
    throw std::invalid_argument("--cases '" + glob + "' matches no case of study " + study + "; its cases:" + list);
  }
  return chosen;
}

CaseRecord read_case(const fs::path& case_dir) {
  if (!fs::exists(case_dir)) return {"not_run"};
  std::ifstream in(case_dir / "summary.json");
  if (!in) return {"incomplete"};
  std::stringstream text;
  text << in.rdbuf();
  // summary.json is the launcher's own flat JSON (json_writer.hpp): "outcome": "<text>", "wall_s": x.
  static const std::regex outcome(R"re("outcome":\s*"((?:[^"\\]|\\.)*)")re");
  static const std::regex wall(R"re("wall_s":\s*([0-9.eE+-]+))re");
  std::smatch m;
  const std::string body = text.str();
  if (!std::regex_search(body, m, outcome)) return {"incomplete"};
  CaseRecord record{m[1].str()};
  if (std::regex_search(body, m, wall)) record.wall_s = std::stod(m[1].str());
  return record;
}

std::optional<double> study_eta_s(double wall_s_done, double sim_s_done, double sim_s_left) {
  if (sim_s_done <= 0.0) return std::nullopt;
  return wall_s_done / sim_s_done * std::max(sim_s_left, 0.0);  // a case can outrun its plan (file edited since)
}

}  // namespace flightsim::launcher
