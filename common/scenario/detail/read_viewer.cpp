// SPDX-License-Identifier: MIT
#include "scenario/detail/read_viewer.hpp"

#include <algorithm>
#include <array>
#include <string_view>

namespace flightsim::scenario::detail {

namespace {

constexpr std::array<std::string_view, 6> quantities{"speed", "u", "v", "w", "p", "q_criterion"};

std::string list(std::span<const std::string_view> names) {
  std::string s;
  for (const auto n : names) s += (s.empty() ? "" : ", ") + std::string(n);
  return "one of " + s;
}

// A text that must be one of `names` (reported with the list otherwise).
void choice(const MapReader& map, std::string_view key, std::span<const std::string_view> names, std::string& out,
            bool empty_ok = false) {
  std::string v;
  if (!map.text(key, v)) return;
  if ((empty_ok && v.empty()) || std::find(names.begin(), names.end(), v) != names.end()) {
    out = v;
    return;
  }
  map.get(key)->report(list(names), "'" + v + "'");
}

void range(const MapReader& map, std::string_view key, std::array<double, 2>& out) {
  const auto f = map.get(key);
  if (!f) return;
  if (!f->node.IsSequence() || f->node.size() != 2) {
    f->report("[min, max]", describe(f->node));
    return;
  }
  try {
    const double lo = f->node[0].as<double>(), hi = f->node[1].as<double>();
    if (!(hi > lo)) {
      f->report("min < max", describe(f->node));
      return;
    }
    out = {lo, hi};
  } catch (const YAML::Exception&) {
    f->report("[min, max] as numbers", describe(f->node));
  }
}

}  // namespace

void read_viewer(const Field& field, ViewerSettings& v) {
  const MapReader map(field, {"width", "height", "fps", "codec", "camera", "camera_distance_m", "render_every",
                              "iso_surfaces", "plane", "chart_window_s", "hud", "live_port"});
  (void)map.integer("width", v.width, 16, 8192);
  (void)map.integer("height", v.height, 16, 8192);
  (void)map.number("fps", v.fps, Range::positive());
  (void)map.text("codec", v.codec);
  if (v.codec.size() != 4) map.get("codec")->report("a four-character code (avc1, mp4v, MJPG, ...)", "'" + v.codec + "'");
  constexpr std::array<std::string_view, 3> cameras{"chase", "side", "top"};
  choice(map, "camera", cameras, v.camera);
  (void)map.number("camera_distance_m", v.camera_distance_m, Range::closed(0.0, 1e6));
  (void)map.integer("render_every", v.render_every, 1, 1 << 20);
  (void)map.number("chart_window_s", v.chart_window_s, Range::positive());
  (void)map.boolean("hud", v.hud);
  (void)map.integer("live_port", v.live_port, 0, 65535);
  if (const auto f = map.get("iso_surfaces")) {
    if (!f->node.IsSequence()) {
      f->report("a sequence of {quantity, value, colour_by, colour_range, opacity}", describe(f->node));
    } else {
      v.iso_surfaces.clear();
      for (std::size_t i = 0; i < f->node.size(); ++i) {
        const MapReader iso(f->element(i), {"quantity", "value", "colour_by", "colour_range", "opacity"});
        ViewerIsoSurface s;
        s.colour_by.clear();
        choice(iso, "quantity", quantities, s.quantity);
        if (!iso.has("quantity")) iso.report_missing("quantity");
        (void)iso.number("value", s.value, {}, true);
        choice(iso, "colour_by", quantities, s.colour_by, true);
        range(iso, "colour_range", s.colour_range);
        (void)iso.number("opacity", s.opacity, Range::closed(0.0, 1.0));
        v.iso_surfaces.push_back(s);
      }
    }
  }
  if (const auto f = map.get("plane")) {
    const MapReader plane(*f, {"normal", "offset_m", "quantity", "colour_range", "vector_stride"});
    constexpr std::array<std::string_view, 4> normals{"x", "y", "z", "none"};
    choice(plane, "normal", normals, v.plane.normal);
    (void)plane.number("offset_m", v.plane.offset_m);
    choice(plane, "quantity", quantities, v.plane.quantity);
    range(plane, "colour_range", v.plane.colour_range);
    (void)plane.integer("vector_stride", v.plane.vector_stride, 0, 1 << 20);
  }
}

}  // namespace flightsim::scenario::detail
