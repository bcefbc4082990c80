// SPDX-License-Identifier: MIT
#include "viewer_svc/src/scene_builder.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

namespace flightsim::viewer {
namespace {

constexpr double deg = 180.0 / std::numbers::pi;
constexpr Rgb palette[8] = {{0.95f, 0.35f, 0.3f}, {0.35f, 0.75f, 1.0f}, {0.5f, 0.9f, 0.4f}, {1.0f, 0.8f, 0.2f},
                            {0.85f, 0.5f, 1.0f}, {0.3f, 0.95f, 0.85f}, {1.0f, 0.55f, 0.1f}, {0.8f, 0.8f, 0.8f}};

void push(std::vector<float>& v, const Vec3& p) {
  v.push_back(static_cast<float>(p[0]));
  v.push_back(static_cast<float>(p[1]));
  v.push_back(static_cast<float>(p[2]));
}
void push(std::vector<float>& v, const Rgb& c) { v.insert(v.end(), {c.r, c.g, c.b}); }

std::string format(const char* fmt, auto... args) {
  char text[256];
  std::snprintf(text, sizeof text, fmt, args...);
  return text;
}

}  // namespace

int rotor_of_part(const std::string& part, const std::vector<RotorGeometry>& rotors) {
  for (std::size_t r = 0; r < rotors.size(); ++r) {
    const std::string& name = rotors[r].name;
    if (part == name || part == "rotor_" + name || part.starts_with(name + "_") || part.ends_with("_" + name)) {
      return static_cast<int>(r);
    }
  }
  return -1;
}

SceneFrame SceneBuilder::build(const SceneInputs& in) {
  SceneFrame frame;
  frame.step = in.step;
  BodySample body;
  body.step = in.step;
  if (in.history != nullptr) {
    if (const BodySample* b = in.history->body_at(in.step)) body = *b;
  }
  const RotorSample* rotor_state = in.history != nullptr ? in.history->rotors_at(in.step) : nullptr;
  frame.body_position_m = body.position_m;
  frame.body_attitude = body.attitude;
  const double distance = config_.camera_distance_m > 0.0 ? config_.camera_distance_m : 3.0 * in.aircraft_size_m;
  frame.camera = follow_camera(config_.camera, body.position_m, body.attitude, distance);

  // Ground grid (inertial, y = 0) around the aircraft, so that motion and altitude show.
  LineSet ground;
  ground.name = "ground";
  ground.inertial = true;
  const double cell = std::max(0.5, std::pow(10.0, std::floor(std::log10(distance))) / 2.0);
  const int half = 20;
  const double cx = std::round(body.position_m[0] / cell) * cell, cz = std::round(body.position_m[2] / cell) * cell;
  for (int i = -half; i <= half; ++i) {
    const Rgb c = i == 0 ? Rgb{0.45f, 0.45f, 0.5f} : Rgb{0.25f, 0.27f, 0.3f};
    push(ground.positions, Vec3{cx + i * cell, 0.0, cz - half * cell});
    push(ground.positions, Vec3{cx + i * cell, 0.0, cz + half * cell});
    push(ground.positions, Vec3{cx - half * cell, 0.0, cz + i * cell});
    push(ground.positions, Vec3{cx + half * cell, 0.0, cz + i * cell});
    for (int k = 0; k < 4; ++k) push(ground.colours, c);
  }
  frame.lines.push_back(std::move(ground));

  add_aircraft(in, rotor_state, frame);
  if (in.lattice != nullptr) {
    add_field(*in.lattice, frame);
    add_plane(plane_source(*in.lattice, in.planes), frame);
  }
  if (config_.hud) {
    add_hud(in, body, rotor_state, frame);
    add_charts(in, body, frame);
  }
  return frame;
}

void SceneBuilder::add_field(const Lattice& lattice, SceneFrame& frame) {
  const LatticeGeometry& g = lattice.geometry;
  for (const IsoLayerConfig& layer : config_.iso_layers) {
    const auto field = lattice.find(layer.quantity);
    if (field.empty()) continue;
    const auto colour = lattice.find(layer.colour_by);
    extract_isosurface(g, field, layer.value, colour, iso_, scratch_);
    DrawMesh mesh;
    mesh.name = "isosurface_" + layer.quantity + "_" + format("%g", layer.value);
    mesh.opacity = layer.opacity;
    mesh.positions = iso_.positions;
    mesh.normals = iso_.normals;
    mesh.indices = iso_.indices;
    mesh.colours.reserve(mesh.positions.size());
    for (std::size_t v = 0; v < iso_.vertex_count(); ++v) {
      push(mesh.colours, colour.empty() ? layer.fixed_colour : colour_map(iso_.colour_values[v], layer.colour_range));
    }
    frame.meshes.push_back(std::move(mesh));
    if (!colour.empty()) frame.colour_bars.push_back({layer.colour_by + " on " + layer.quantity + "=" + format("%g", layer.value), layer.colour_range});
  }

}

// The plane is drawn from a sampled plane of the same normal within one volume spacing of the
// configured offset (finer), else from the volume lattice's nearest layer.
const Lattice& SceneBuilder::plane_source(const Lattice& volume, const std::vector<Lattice>* planes) const {
  const PlaneConfig& pc = config_.plane;
  if (planes == nullptr || pc.normal == PlaneAxis::none) return volume;
  const int axis = pc.normal == PlaneAxis::x ? 0 : pc.normal == PlaneAxis::y ? 1 : 2;
  const Lattice* best = &volume;
  float best_distance = volume.geometry.spacing_m[axis];
  for (const Lattice& plane : *planes) {
    if (plane.geometry.dims[axis] != 1) continue;
    const float distance = std::abs(plane.geometry.origin_m[axis] - pc.offset_m);
    if (distance <= best_distance) best = &plane, best_distance = distance;
  }
  return *best;
}

void SceneBuilder::add_plane(const Lattice& lattice, SceneFrame& frame) const {
  const LatticeGeometry& g = lattice.geometry;
  const PlaneConfig& pc = config_.plane;
  const auto plane_values = lattice.find(pc.quantity);
  if (pc.normal == PlaneAxis::none || plane_values.empty()) return;
  const int axis = pc.normal == PlaneAxis::x ? 0 : pc.normal == PlaneAxis::y ? 1 : 2;
  const int index = g.dims[axis] == 1 ? 0 : static_cast<int>(std::lround((pc.offset_m - g.origin_m[axis]) / g.spacing_m[axis]));
  if (index < 0 || index >= g.dims[axis]) return;
  const int a1 = (axis + 1) % 3, a2 = (axis + 2) % 3;
  auto point = [&](int s, int t) {
    int p[3];
    p[axis] = index, p[a1] = s, p[a2] = t;
    return std::array<int, 3>{p[0], p[1], p[2]};
  };
  DrawMesh plane;
  plane.name = "plane";
  plane.lit = false;
  plane.opacity = pc.opacity;
  const int n1 = g.dims[a1], n2 = g.dims[a2];
  for (int t = 0; t < n2; ++t)
    for (int s = 0; s < n1; ++s) {
      const auto p = point(s, t);
      const auto x = g.position(p[0], p[1], p[2]);
      plane.positions.insert(plane.positions.end(), x.begin(), x.end());
      push(plane.colours, colour_map(plane_values[g.index(p[0], p[1], p[2])], pc.colour_range));
    }
  for (int t = 0; t + 1 < n2; ++t)
    for (int s = 0; s + 1 < n1; ++s) {
      const auto v = static_cast<std::uint32_t>(s + n1 * t), n = static_cast<std::uint32_t>(n1);
      plane.indices.insert(plane.indices.end(), {v, v + 1, v + n + 1, v, v + n + 1, v + n});
    }
  frame.meshes.push_back(std::move(plane));
  frame.colour_bars.push_back({pc.quantity + " (plane)", pc.colour_range});

  const auto u = lattice.find("u"), v = lattice.find("v"), w = lattice.find("w");
  if (pc.vector_stride <= 0 || u.empty() || v.empty() || w.empty()) return;
  const float length = pc.vector_length_m > 0.0f ? pc.vector_length_m : 2.5f * pc.vector_stride * g.spacing_m[a1];
  const float scale = length / std::max(1e-6f, pc.colour_range.max);
  LineSet vectors;
  vectors.name = "vectors";
  for (int t = pc.vector_stride / 2; t < n2; t += pc.vector_stride)
    for (int s = pc.vector_stride / 2; s < n1; s += pc.vector_stride) {
      const auto p = point(s, t);
      const std::size_t at = g.index(p[0], p[1], p[2]);
      const auto x = g.position(p[0], p[1], p[2]);
      const Vec3 start{x[0], x[1], x[2]};
      const Vec3 vel{u[at], v[at], w[at]};
      const Vec3 end = start + static_cast<double>(scale) * vel;
      const Rgb c = colour_map(static_cast<float>(norm(vel)), pc.colour_range);
      push(vectors.positions, start);
      push(vectors.positions, end);
      push(vectors.colours, Rgb{0.95f, 0.95f, 0.95f});
      push(vectors.colours, c);
    }
  frame.lines.push_back(std::move(vectors));
}

void SceneBuilder::add_aircraft(const SceneInputs& in, const RotorSample* rotor_state, SceneFrame& frame) const {
  static const std::vector<RotorGeometry> none;
  const std::vector<RotorGeometry>& rotors = in.rotors != nullptr ? *in.rotors : none;
  std::vector<Quat> spin(rotors.size());
  for (std::size_t r = 0; r < rotors.size(); ++r) {
    const double angle = rotor_state != nullptr && r < rotor_state->angle_rad.size() ? rotor_state->angle_rad[r] : 0.0;
    spin[r] = axis_angle(normalized_or_zero(rotors[r].axis_body), angle);
  }
  if (in.surface != nullptr && !in.surface->triangles.empty()) {
    const AircraftSurface& s = *in.surface;
    std::vector<int> part_rotor(s.parts.size());
    for (std::size_t p = 0; p < s.parts.size(); ++p) part_rotor[p] = rotor_of_part(s.parts[p], rotors);
    DrawMesh mesh;  // flat shaded: three vertices of its own per triangle
    mesh.name = "aircraft";
    const std::size_t triangles = s.triangles.size() / 3;
    for (std::size_t t = 0; t < triangles; ++t) {
      const std::size_t part = t < s.part_of_triangle.size() ? s.part_of_triangle[t] : 0;
      const int rotor = part < part_rotor.size() ? part_rotor[part] : -1;
      Vec3 p[3];
      for (int c = 0; c < 3; ++c) {
        const std::size_t v = s.triangles[3 * t + static_cast<std::size_t>(c)];
        if (3 * v + 2 >= s.vertices_m.size()) return;  // a malformed mesh draws nothing
        p[c] = {s.vertices_m[3 * v], s.vertices_m[3 * v + 1], s.vertices_m[3 * v + 2]};
        if (rotor >= 0) {
          const RotorGeometry& rg = rotors[static_cast<std::size_t>(rotor)];
          p[c] = rg.hub_body_m + rotate(spin[static_cast<std::size_t>(rotor)], p[c] - rg.hub_body_m);
        }
      }
      const Vec3 n = normalized_or_zero(cross(p[1] - p[0], p[2] - p[0]));
      const Rgb colour = rotor >= 0 ? Rgb{0.95f, 0.6f, 0.25f} : Rgb{0.78f, 0.8f, 0.84f};
      for (int c = 0; c < 3; ++c) {
        push(mesh.positions, p[c]);
        push(mesh.normals, n);
        push(mesh.colours, colour);
        mesh.indices.push_back(static_cast<std::uint32_t>(mesh.indices.size()));
      }
    }
    frame.meshes.push_back(std::move(mesh));
  }
  // Rotor discs and blade lines, always drawn: they show the rotors turn even without a mesh.
  LineSet discs;
  discs.name = "rotor_discs";
  for (std::size_t r = 0; r < rotors.size(); ++r) {
    const RotorGeometry& rg = rotors[r];
    const bool stopped = rotor_state != nullptr && r < rotor_state->stopped.size() && rotor_state->stopped[r];
    const Rgb ring = stopped ? Rgb{0.95f, 0.2f, 0.2f} : Rgb{0.6f, 0.65f, 0.7f};
    Vec3 a, b;
    plane_basis(normalized_or_zero(rg.axis_body), a, b);
    constexpr int segments = 32;
    for (int k = 0; k < segments; ++k) {
      const double t0 = 2.0 * std::numbers::pi * k / segments, t1 = 2.0 * std::numbers::pi * (k + 1) / segments;
      push(discs.positions, rg.hub_body_m + rg.radius_m * (std::cos(t0) * a + std::sin(t0) * b));
      push(discs.positions, rg.hub_body_m + rg.radius_m * (std::cos(t1) * a + std::sin(t1) * b));
      push(discs.colours, ring);
      push(discs.colours, ring);
    }
    for (int blade = 0; blade < std::max(1, rg.blades); ++blade) {
      const Vec3 tip = rotate(spin[r], std::cos(2.0 * std::numbers::pi * blade / std::max(1, rg.blades)) * a +
                                           std::sin(2.0 * std::numbers::pi * blade / std::max(1, rg.blades)) * b);
      push(discs.positions, rg.hub_body_m);
      push(discs.positions, rg.hub_body_m + rg.radius_m * tip);
      push(discs.colours, Rgb{1.0f, 0.75f, 0.35f});
      push(discs.colours, Rgb{1.0f, 0.75f, 0.35f});
    }
  }
  frame.lines.push_back(std::move(discs));
}

void SceneBuilder::add_hud(const SceneInputs& in, const BodySample& body, const RotorSample* rotor_state, SceneFrame& frame) const {
  const Attitude att = attitude_angles(body.attitude);
  const Vec3& v = body.velocity_m_s;
  frame.hud_lines.push_back(format("t %.3f s   step %lld", body.time_s, static_cast<long long>(in.step)));
  frame.hud_lines.push_back(format("altitude %.2f m", body.position_m[1]));
  frame.hud_lines.push_back(format("speed %.2f m/s  (%.1f km/h, climb %.2f m/s)", norm(v), 3.6 * norm(v), v[1]));
  frame.hud_lines.push_back(format("roll %.1f  pitch %.1f  yaw %.1f deg", att.roll * deg, att.pitch * deg, att.yaw * deg));
  if (rotor_state == nullptr) return;
  frame.hud_lines.push_back("phase " + (rotor_state->phase.empty() ? std::string("-") : rotor_state->phase));
  std::string line = "rpm";
  for (std::size_t r = 0; r < rotor_state->rpm.size(); ++r) {
    const std::string name = r < rotor_state->names.size() ? rotor_state->names[r] : std::to_string(r);
    line += format("  %s %.0f%s", name.c_str(), rotor_state->rpm[r], r < rotor_state->stopped.size() && rotor_state->stopped[r] ? " (stopped)" : "");
    if ((r + 1) % 4 == 0 && r + 1 < rotor_state->rpm.size()) {
      frame.hud_lines.push_back(line);
      line = "   ";
    }
  }
  frame.hud_lines.push_back(line);
}

void SceneBuilder::add_charts(const SceneInputs& in, const BodySample& body, SceneFrame& frame) const {
  if (in.history == nullptr) return;
  const double t_end = body.time_s, t_begin = t_end - config_.chart_window_s;
  StripChart attitude{"attitude", "deg", t_begin, t_end, {{"roll", palette[0], {}, {}}, {"pitch", palette[1], {}, {}}, {"yaw", palette[2], {}, {}}}};
  for (const BodySample& b : in.history->bodies()) {
    if (b.step > in.step || b.time_s < t_begin) continue;
    const Attitude a = attitude_angles(b.attitude);
    const double values[3] = {a.roll * deg, a.pitch * deg, a.yaw * deg};
    for (int k = 0; k < 3; ++k) {
      attitude.series[static_cast<std::size_t>(k)].t_s.push_back(b.time_s);
      attitude.series[static_cast<std::size_t>(k)].value.push_back(values[k]);
    }
  }
  frame.charts.push_back(std::move(attitude));
  StripChart rpm{"rotor speed", "rpm", t_begin, t_end, {}};
  for (const RotorSample& r : in.history->rotors()) {
    if (r.step > in.step || r.time_s < t_begin) continue;
    for (std::size_t k = 0; k < r.rpm.size(); ++k) {
      if (rpm.series.size() <= k) rpm.series.push_back({k < r.names.size() ? r.names[k] : std::to_string(k), palette[k % 8], {}, {}});
      rpm.series[k].t_s.push_back(r.time_s);
      rpm.series[k].value.push_back(r.rpm[k]);
    }
  }
  frame.charts.push_back(std::move(rpm));
}

}  // namespace flightsim::viewer
