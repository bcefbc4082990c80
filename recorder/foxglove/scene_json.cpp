// SPDX-License-Identifier: MIT
#include "scene_json.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <numbers>

#include "viewer_svc/src/colour_map.hpp"
#include "viewer_svc/src/view_math.hpp"

namespace flightsim::foxglove {

namespace {

// A small JSON writer for large arrays of numbers: nlohmann would write 17 digits each.
struct Json {
  std::string s;
  void raw(std::string_view t) { s += t; }
  void num(double v, int decimals) {
    if (!std::isfinite(v)) v = 0.0;
    char buf[32];
    const auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed, decimals);
    std::string_view t(buf, static_cast<std::size_t>(r.ptr - buf));
    // Trailing zeros carry nothing.
    if (t.find('.') != std::string_view::npos) {
      while (t.back() == '0') t.remove_suffix(1);
      if (t.back() == '.') t.remove_suffix(1);
    }
    if (t == "-0") t = "0";
    s += t;
  }
  void str(std::string_view t) {
    s += '"';
    for (const char c : t) {
      if (c == '"' || c == '\\') s += '\\';
      if (static_cast<unsigned char>(c) >= 0x20) s += c;
    }
    s += '"';
  }
  void time(std::uint64_t ns) {
    raw("{\"sec\":");
    s += std::to_string(ns / 1'000'000'000u);
    raw(",\"nsec\":");
    s += std::to_string(ns % 1'000'000'000u);
    raw("}");
  }
  void vec(double x, double y, double z) {
    raw("{\"x\":");
    num(x, 4);
    raw(",\"y\":");
    num(y, 4);
    raw(",\"z\":");
    num(z, 4);
    raw("}");
  }
  void colour(float r, float g, float b, float a) {
    raw("{\"r\":");
    num(r, 3);
    raw(",\"g\":");
    num(g, 3);
    raw(",\"b\":");
    num(b, 3);
    raw(",\"a\":");
    num(a, 3);
    raw("}");
  }
  void identity_pose() { raw("\"pose\":{\"position\":{\"x\":0,\"y\":0,\"z\":0},\"orientation\":{\"x\":0,\"y\":0,\"z\":0,\"w\":1}}"); }
};

void entity_head(Json& j, const std::string& id, const char* frame, std::uint64_t ns) {
  j.raw("{\"timestamp\":");
  j.time(ns);
  j.raw(",\"frame_id\":");
  j.str(frame);
  j.raw(",\"id\":");
  j.str(id);
  j.raw(",\"lifetime\":{\"sec\":0,\"nsec\":0},\"frame_locked\":true,\"metadata\":[],\"arrows\":[],\"cubes\":[],"
        "\"spheres\":[],\"cylinders\":[],\"texts\":[],\"models\":[],");
}

// Whether every vertex has the first one's colour (then `color` alone says it).
bool uniform(const std::vector<float>& colours) {
  for (std::size_t i = 3; i + 2 < colours.size(); i += 3) {
    if (colours[i] != colours[0] || colours[i + 1] != colours[1] || colours[i + 2] != colours[2]) return false;
  }
  return true;
}

void triangles(Json& j, const std::vector<float>& positions, const std::vector<float>& colours,
               const std::vector<std::uint32_t>& indices, float alpha) {
  j.raw("{");
  j.identity_pose();
  j.raw(",\"points\":[");
  const std::size_t n = positions.size() / 3;
  for (std::size_t v = 0; v < n; ++v) {
    if (v > 0) j.raw(",");
    j.vec(positions[3 * v], positions[3 * v + 1], positions[3 * v + 2]);
  }
  j.raw("],\"color\":");
  const bool one_colour = colours.size() < 3 || uniform(colours);
  if (colours.size() >= 3) j.colour(colours[0], colours[1], colours[2], alpha);
  else j.colour(0.8f, 0.8f, 0.8f, alpha);
  j.raw(",\"colors\":[");
  for (std::size_t v = 0; !one_colour && v < n && 3 * v + 2 < colours.size(); ++v) {
    if (v > 0) j.raw(",");
    j.colour(colours[3 * v], colours[3 * v + 1], colours[3 * v + 2], alpha);
  }
  j.raw("],\"indices\":[");
  bool in_order = indices.size() == n;
  for (std::size_t i = 0; in_order && i < indices.size(); ++i) in_order = indices[i] == i;
  for (std::size_t i = 0; !in_order && i < indices.size(); ++i) {
    if (i > 0) j.raw(",");
    j.s += std::to_string(indices[i]);
  }
  j.raw("]}");
}

void lines(Json& j, const viewer::LineSet& set) {
  j.raw("{\"type\":2,");  // LINE_LIST: pairs of points
  j.identity_pose();
  j.raw(",\"thickness\":2,\"scale_invariant\":true,\"points\":[");
  const std::size_t n = set.positions.size() / 3;
  for (std::size_t v = 0; v < n; ++v) {
    if (v > 0) j.raw(",");
    j.vec(set.positions[3 * v], set.positions[3 * v + 1], set.positions[3 * v + 2]);
  }
  j.raw("],\"color\":{\"r\":0.7,\"g\":0.7,\"b\":0.7,\"a\":1},\"colors\":[");
  for (std::size_t v = 0; v < n && 3 * v + 2 < set.colours.size(); ++v) {
    if (v > 0) j.raw(",");
    j.colour(set.colours[3 * v], set.colours[3 * v + 1], set.colours[3 * v + 2], 1.0f);
  }
  j.raw("],\"indices\":[]}");
}

// A fan of `segments` triangles over each rotor's disc, one colour per rotor.
void rotor_discs(Json& j, const RotorDiscs& d) {
  const auto& rotors = *d.rotors;
  double full = d.rpm_full_scale;
  if (full <= 0.0 && d.state != nullptr) {
    for (const double r : d.state->rpm) full = std::max(full, std::abs(r));
  }
  constexpr int segments = 24;
  std::vector<float> positions, colours;
  std::vector<std::uint32_t> indices;
  for (std::size_t r = 0; r < rotors.size(); ++r) {
    const viewer::RotorGeometry& g = rotors[r];
    const double rpm = d.state != nullptr && r < d.state->rpm.size() ? std::abs(d.state->rpm[r]) : 0.0;
    const bool stopped = d.state != nullptr && r < d.state->stopped.size() && d.state->stopped[r];
    const viewer::Rgb c = stopped ? viewer::Rgb{0.35f, 0.35f, 0.38f}
                                  : viewer::colour_map(full > 0.0 ? static_cast<float>(rpm / full) : 0.0f);
    Vec3 a, b;
    viewer::plane_basis(normalized_or_zero(g.axis_body), a, b);
    const auto base = static_cast<std::uint32_t>(positions.size() / 3);
    auto push = [&](const Vec3& p) {
      positions.insert(positions.end(), {static_cast<float>(p.x), static_cast<float>(p.y), static_cast<float>(p.z)});
      colours.insert(colours.end(), {c.r, c.g, c.b});
    };
    push(g.hub_body_m);
    for (int k = 0; k < segments; ++k) {
      const double t = 2.0 * std::numbers::pi * k / segments;
      push(g.hub_body_m + g.radius_m * (std::cos(t) * a + std::sin(t) * b));
    }
    for (int k = 0; k < segments; ++k) {
      indices.insert(indices.end(), {base, base + 1 + static_cast<std::uint32_t>(k),
                                     base + 1 + static_cast<std::uint32_t>((k + 1) % segments)});
    }
  }
  triangles(j, positions, colours, indices, 0.45f);
}

}  // namespace

std::string scene_update_json_schema() {
  return R"({"title":"foxglove.SceneUpdate","type":"object","properties":{"deletions":{"type":"array","items":{"type":"object","properties":{"timestamp":{"type":"object"},"type":{"type":"integer"},"id":{"type":"string"}}}},"entities":{"type":"array","items":{"type":"object","properties":{"timestamp":{"type":"object"},"frame_id":{"type":"string"},"id":{"type":"string"},"lifetime":{"type":"object"},"frame_locked":{"type":"boolean"},"triangles":{"type":"array"},"lines":{"type":"array"}}}}}})";
}

std::string frame_transforms_json_schema() {
  return R"({"title":"foxglove.FrameTransforms","type":"object","properties":{"transforms":{"type":"array","items":{"type":"object","properties":{"timestamp":{"type":"object"},"parent_frame_id":{"type":"string"},"child_frame_id":{"type":"string"},"translation":{"type":"object"},"rotation":{"type":"object"}}}}}})";
}

std::string scene_update_json(const SceneSelection& selection, std::uint64_t timestamp_ns,
                              const std::vector<std::string>& previous_entities, std::vector<std::string>& entities) {
  entities.clear();
  Json j;
  j.s.reserve(1u << 20);
  j.raw("{\"entities\":[");
  bool first = true;
  auto next = [&] {
    if (!first) j.raw(",");
    first = false;
  };
  auto id_of = [&](const std::string& name, const char* kind) {
    return name.empty() ? kind + std::to_string(entities.size()) : name;
  };
  for (const viewer::DrawMesh* mesh : selection.meshes) {
    if (mesh->indices.empty()) continue;
    next();
    entities.push_back(id_of(mesh->name, "mesh_"));
    entity_head(j, entities.back(), mesh->inertial ? "world" : "body", timestamp_ns);
    j.raw("\"lines\":[],\"triangles\":[");
    triangles(j, mesh->positions, mesh->colours, mesh->indices, mesh->opacity);
    j.raw("]}");
  }
  for (const viewer::LineSet* set : selection.lines) {
    if (set->positions.empty()) continue;
    next();
    entities.push_back(id_of(set->name, "lines_"));
    entity_head(j, entities.back(), set->inertial ? "world" : "body", timestamp_ns);
    j.raw("\"triangles\":[],\"lines\":[");
    lines(j, *set);
    j.raw("]}");
  }
  if (selection.discs.rotors != nullptr && !selection.discs.rotors->empty()) {
    next();
    entities.push_back("rotor_disc_fill");
    entity_head(j, entities.back(), "body", timestamp_ns);
    j.raw("\"lines\":[],\"triangles\":[");
    rotor_discs(j, selection.discs);
    j.raw("]}");
  }
  j.raw("],\"deletions\":[");
  first = true;
  for (const std::string& id : previous_entities) {
    if (std::find(entities.begin(), entities.end(), id) != entities.end()) continue;
    next();
    j.raw("{\"timestamp\":");
    j.time(timestamp_ns);
    j.raw(",\"type\":0,\"id\":");  // MATCHING_ID
    j.str(id);
    j.raw("}");
  }
  j.raw("]}");
  return std::move(j.s);
}

std::string frame_transforms_json(const viewer::BodySample& body, std::uint64_t timestamp_ns) {
  Json j;
  const double h = std::numbers::sqrt2 / 2.0;  // +90 degrees about x: the inertial y (up) onto map's z
  j.raw("{\"transforms\":[{\"timestamp\":");
  j.time(timestamp_ns);
  j.raw(",\"parent_frame_id\":\"map\",\"child_frame_id\":\"world\",\"translation\":{\"x\":0,\"y\":0,\"z\":0},"
        "\"rotation\":{\"x\":");
  j.num(h, 9);
  j.raw(",\"y\":0,\"z\":0,\"w\":");
  j.num(h, 9);
  j.raw("}},{\"timestamp\":");
  j.time(timestamp_ns);
  j.raw(",\"parent_frame_id\":\"world\",\"child_frame_id\":\"body\",\"translation\":");
  j.vec(body.position_m.x, body.position_m.y, body.position_m.z);
  j.raw(",\"rotation\":{\"x\":");
  j.num(body.attitude.x, 9);
  j.raw(",\"y\":");
  j.num(body.attitude.y, 9);
  j.raw(",\"z\":");
  j.num(body.attitude.z, 9);
  j.raw(",\"w\":");
  j.num(body.attitude.w, 9);
  j.raw("}}]}");
  return std::move(j.s);
}

}  // namespace flightsim::foxglove
