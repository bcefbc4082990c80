// SPDX-License-Identifier: MIT
#include "scenario/detail/read_aircraft.hpp"

#include <algorithm>
#include <cmath>
#include <regex>
#include <set>
#include <string>

#include <Eigen/Dense>

namespace flightsim::scenario::detail {

namespace {

// Keys allowed both per rotor and in `rotor_defaults`; a rotor adds its name and hub.
constexpr std::string_view blade_keys[] = {"axis",        "spin",      "radius_m",       "blades",
                                           "root_chord_m", "tip_chord_m", "root_cutout", "twist_deg",
                                           "twist_rad",   "collective_deg", "collective_rad", "airfoil",
                                           "hover_rpm",   "hub"};
constexpr std::string_view rotor_keys[] = {"name",         "hub_m",     "axis",        "spin",
                                           "radius_m",     "blades",    "root_chord_m", "tip_chord_m",
                                           "root_cutout",  "twist_deg", "twist_rad",   "collective_deg",
                                           "collective_rad", "airfoil", "hover_rpm", "tilt",
                                           "hub"};

// Keys every rotor needs, from its own entry or from rotor_defaults.
constexpr std::string_view required_blade_keys[] = {"radius_m", "blades", "root_chord_m", "tip_chord_m",
                                                    "hover_rpm"};

// A direction, normalised; a zero vector is reported as not `what`.
void read_unit_axis(const Field& field, Vec3& out, std::string_view what) {
  const auto axis = read_vec3(field);
  if (!axis) return;
  const double norm = std::hypot((*axis)[0], (*axis)[1], (*axis)[2]);
  if (norm > 0.0) out = {(*axis)[0] / norm, (*axis)[1] / norm, (*axis)[2] / norm};
  else field.report(std::string(what), describe(field.node));
}

// Reads whichever blade keys `map` holds onto `rotor`; adds the keys present to `seen`.
void read_blade_keys(const MapReader& map, RotorSpec& rotor, std::set<std::string, std::less<>>& seen) {
  for (const std::string_view key : blade_keys) {
    if (map.has(key)) seen.emplace(key);
  }
  if (const auto f = map.get("axis")) read_unit_axis(*f, rotor.axis, "a non-zero thrust axis");
  if (const auto f = map.get("spin")) {
    if (f->node.IsScalar() && (f->node.Scalar() == "1" || f->node.Scalar() == "-1" || f->node.Scalar() == "+1")) {
      rotor.spin = f->node.Scalar() == "-1" ? -1 : 1;
    } else {
      f->report("1 (counter-clockwise seen from the thrust side) or -1 (clockwise)", describe(f->node));
    }
  }
  (void)map.number("radius_m", rotor.radius_m, Range::positive());
  (void)map.integer("blades", rotor.blades, 1, 16);
  (void)map.number("root_chord_m", rotor.root_chord_m, Range::positive());
  (void)map.number("tip_chord_m", rotor.tip_chord_m, Range::positive());
  (void)map.number("root_cutout", rotor.root_cutout, Range::half_open(0.0, 1.0));
  read_angle(map, "twist_deg", "twist_rad", rotor.twist_rad, -90.0, 90.0);
  read_angle(map, "collective_deg", "collective_rad", rotor.collective_rad, -90.0, 90.0);
  if (const auto f = map.get("airfoil")) {
    static const std::regex naca4{"naca[0-9]{4}"};
    const auto name = read_text(*f);
    if (name && std::regex_match(*name, naca4)) {
      rotor.airfoil = *name;
    } else if (name) {
      f->report("a NACA 4-digit airfoil such as 'naca0012'", describe(f->node));
    }
  }
  (void)map.number("hover_rpm", rotor.hover_rpm, Range::positive());
  (void)map.enumeration("hub", rotor.hub);
}

// `tilt: {pivot_m: [x, y, z], axis: [ax, ay, az]}`: the nacelle's pivot line (axis optional).
void read_tilt(const Field& field, RotorSpec& rotor) {
  const MapReader map(field, {"pivot_m", "axis"});
  if (!map.valid()) return;
  NacelleTilt tilt;
  (void)map.vec3("pivot_m", tilt.pivot_m, {}, true);
  if (const auto f = map.get("axis")) read_unit_axis(*f, tilt.axis, "a non-zero tilt axis");
  rotor.tilt = tilt;
}

std::vector<RotorSpec> read_rotors(const MapReader& aircraft) {
  RotorSpec defaults;
  std::set<std::string, std::less<>> default_keys;
  if (const auto f = aircraft.get("rotor_defaults")) {
    const MapReader map(*f, blade_keys);
    read_blade_keys(map, defaults, default_keys);
  }
  std::vector<RotorSpec> rotors;
  const auto list = aircraft.need("rotors");
  if (!list) return rotors;
  if (!list->node.IsSequence() || list->node.size() == 0) {
    list->report("a non-empty sequence of rotors", describe(list->node));
    return rotors;
  }
  for (std::size_t i = 0; i < list->node.size(); ++i) {
    const MapReader map(list->element(i), rotor_keys);
    if (!map.valid()) continue;
    RotorSpec rotor = defaults;
    std::set<std::string, std::less<>> seen = default_keys;
    if (map.text("name", rotor.name, true)) {
      const bool repeated = std::any_of(rotors.begin(), rotors.end(), [&](const RotorSpec& r) { return r.name == rotor.name; });
      if (repeated) map.get("name")->report("a rotor name not used before", "'" + rotor.name + "' again");
    }
    (void)map.vec3("hub_m", rotor.hub_m, {}, true);
    read_blade_keys(map, rotor, seen);
    if (const auto f = map.get("tilt")) read_tilt(*f, rotor);
    if (!map.has("spin")) map.report_missing("spin");
    for (const std::string_view key : required_blade_keys) {
      if (!seen.contains(key)) map.report_missing(key, "give it here or in rotor_defaults");
    }
    rotors.push_back(std::move(rotor));
  }
  return rotors;
}

// A 3×3 matrix as three rows of three numbers, row-major.
std::optional<Mat3> read_mat3(const Field& field) {
  const auto bad = [&] {
    field.report("3 rows of 3 numbers [[Ixx, Ixy, Ixz], [Iyx, Iyy, Iyz], [Izx, Izy, Izz]]", describe(field.node));
    return std::nullopt;
  };
  if (!field.node.IsSequence() || field.node.size() != 3) return bad();
  Mat3 m{};
  bool ok = true;
  for (std::size_t r = 0; r < 3; ++r) {
    const Field row = field.element(r);
    const auto values = read_vec3(row);
    if (!values) {
      ok = false;
      continue;
    }
    for (std::size_t c = 0; c < 3; ++c) m[3 * r + c] = (*values)[c];
  }
  if (!ok) return std::nullopt;
  return m;
}

// A physical inertia tensor: symmetric, positive definite, and its principal moments obey
// the triangle inequality (I1 + I2 >= I3 for any mass distribution).
void check_inertia(const Field& field, Mat3& m) {
  const double scale = *std::max_element(m.begin(), m.end(), [](double a, double b) { return std::abs(a) < std::abs(b); });
  const double tol = 1e-9 * std::abs(scale);
  for (int r = 0; r < 3; ++r) {
    for (int c = r + 1; c < 3; ++c) {
      if (std::abs(m[3 * r + c] - m[3 * c + r]) > tol) {
        field.report("a symmetric matrix",
                     "I[" + std::to_string(r) + "][" + std::to_string(c) + "] = " + format_number(m[3 * r + c]) + " but I[" +
                         std::to_string(c) + "][" + std::to_string(r) + "] = " + format_number(m[3 * c + r]));
        return;
      }
      const double mean = 0.5 * (m[3 * r + c] + m[3 * c + r]);
      m[3 * r + c] = m[3 * c + r] = mean;
    }
  }
  const Eigen::Matrix3d tensor = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(m.data());
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(tensor, Eigen::EigenvaluesOnly);
  const Eigen::Vector3d moments = solver.eigenvalues();  // ascending
  if (moments[0] <= 0.0) {
    field.report("a positive definite matrix", "principal moments " + format_number(moments[0]) + ", " +
                                                   format_number(moments[1]) + ", " + format_number(moments[2]));
    return;
  }
  if (moments[0] + moments[1] < moments[2] * (1.0 - 1e-9)) {
    field.report("principal moments with I1 + I2 >= I3 (a real mass distribution)",
                 format_number(moments[0]) + " + " + format_number(moments[1]) + " < " + format_number(moments[2]));
  }
}

}  // namespace

Aircraft read_aircraft(const Field& field) {
  Aircraft aircraft;
  aircraft.source_file = field.source->path;
  const MapReader map(field, {"name", "kind", "reference_length_m", "size_m", "mass_kg", "inertia_kg_m2",
                              "thrust_coefficient_n_per_rpm2", "torque_coefficient_nm_per_rpm2", "rotor_defaults",
                              "rotors"});
  if (!map.valid()) return aircraft;
  (void)map.text("name", aircraft.name, true);
  (void)map.enumeration("kind", aircraft.kind, true);
  (void)map.number("reference_length_m", aircraft.reference_length_m, Range::positive(), true);
  (void)map.vec3("size_m", aircraft.size_m, Range::positive(), true);
  (void)map.number("mass_kg", aircraft.mass_kg, Range::positive(), true);
  if (const auto f = map.need("inertia_kg_m2")) {
    if (auto inertia = read_mat3(*f)) {
      check_inertia(*f, *inertia);
      aircraft.inertia_kg_m2 = *inertia;
    }
  }
  (void)map.number("thrust_coefficient_n_per_rpm2", aircraft.thrust_coefficient_n_per_rpm2, Range::positive(), true);
  (void)map.number("torque_coefficient_nm_per_rpm2", aircraft.torque_coefficient_nm_per_rpm2, Range::non_negative(),
                   true);
  aircraft.rotors = read_rotors(map);
  return aircraft;
}

}  // namespace flightsim::scenario::detail
