// SPDX-License-Identifier: MIT
#include "rotor/polar_file.hpp"

#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>

namespace flightsim::solver {

namespace {

[[noreturn]] void fail(const std::filesystem::path& file, int line, const std::string& expected,
                       const std::string& found) {
  throw PolarError(file.string() + ":" + std::to_string(line) + ": expected " + expected + ", found " + found);
}

bool parse_row(const std::string& text, double (&v)[3]) {
  std::istringstream in(text);
  char comma = 0;
  if (!(in >> v[0] >> comma) || comma != ',' || !(in >> v[1] >> comma) || comma != ',' || !(in >> v[2])) return false;
  in >> std::ws;
  return in.eof() && std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]);
}

}  // namespace

AirfoilPolar read_polar_csv(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw PolarError("cannot open airfoil polar " + file.string());
  AirfoilPolar polar;
  polar.name = file.stem().string();
  std::string text;
  int line = 0;
  bool header = false;
  while (std::getline(in, text)) {
    ++line;
    if (!text.empty() && text.back() == '\r') text.pop_back();
    if (text.empty() || text[0] == '#') continue;
    if (!header) {
      if (text != "alpha_deg,cl,cd") fail(file, line, "the header \"alpha_deg,cl,cd\"", "\"" + text + "\"");
      header = true;
      continue;
    }
    double v[3];
    if (!parse_row(text, v)) fail(file, line, "three numbers \"alpha_deg,cl,cd\"", "\"" + text + "\"");
    if (v[2] < 0.0) fail(file, line, "cd >= 0", std::to_string(v[2]));
    const double a = v[0] * std::numbers::pi / 180.0;
    if (!polar.alpha_rad.empty() && !(a > polar.alpha_rad.back()))
      fail(file, line, "alpha_deg increasing", std::to_string(v[0]) + " after a larger or equal value");
    polar.alpha_rad.push_back(a), polar.cl.push_back(v[1]), polar.cd.push_back(v[2]);
  }
  if (!header) fail(file, line, "the header \"alpha_deg,cl,cd\"", "end of file");
  const auto deg = [&](std::size_t i) { return std::to_string(polar.alpha_rad[i] * 180.0 / std::numbers::pi); };
  if (polar.alpha_rad.size() < 2) fail(file, line, "at least two rows", std::to_string(polar.alpha_rad.size()));
  if (std::abs(polar.alpha_rad.front() + std::numbers::pi) > 1e-9 || std::abs(polar.alpha_rad.back() - std::numbers::pi) > 1e-9)
    fail(file, line, "alpha_deg from -180 to 180 (the full circle: reverse flow)",
         deg(0) + " to " + deg(polar.alpha_rad.size() - 1));
  return polar;
}

std::filesystem::path find_polar_file(const std::string& airfoil, const std::filesystem::path& aircraft_file,
                                      const std::vector<std::filesystem::path>& more_dirs) {
  const std::filesystem::path base = aircraft_file.parent_path();
  std::vector<std::filesystem::path> tried;
  if (airfoil.size() > 4 && airfoil.ends_with(".csv")) {
    std::filesystem::path p(airfoil);
    tried.push_back(p.is_relative() ? base / p : p);
  } else {
    tried.push_back(base.parent_path() / "airfoils" / (airfoil + ".csv"));
    for (const auto& d : more_dirs) tried.push_back(d / (airfoil + ".csv"));
  }
  for (const auto& p : tried)
    if (std::filesystem::exists(p)) return p;
  std::string list;
  for (const auto& p : tried) list += (list.empty() ? "" : ", ") + p.string();
  throw PolarError("airfoil \"" + airfoil + "\" of " + aircraft_file.string() + ": no polar table found (looked at " +
                   list + ")");
}

}  // namespace flightsim::solver
