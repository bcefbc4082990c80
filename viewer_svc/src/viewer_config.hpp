// SPDX-License-Identifier: MIT
// The viewer's settings. What the picture is (size, frame rate, camera, isosurfaces, plane,
// charts, HUD, live page) is the scenario's `viewer:` section, scenario::ViewerSettings, with
// its defaults declared there once; ViewerConfig is the viewer's typed form of it (enums,
// floats, colours), plus what only the viewer process has (anti-aliasing, video file, live
// page address, lag). The command line overrides both (viewer_svc/node/viewer_options).
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "scenario/scenario.hpp"
#include "viewer_svc/src/camera.hpp"
#include "viewer_svc/src/colour_map.hpp"

namespace flightsim::viewer {

struct IsoLayerConfig {
  std::string quantity;           // speed, q_criterion, ...
  float value = 0.0f;
  std::string colour_by;          // quantity for the colour; "" or missing: fixed colour
  ColourRange colour_range{0.0f, 50.0f};
  Rgb fixed_colour{0.8f, 0.8f, 0.85f};
  float opacity = 1.0f;
};

enum class PlaneAxis { none, x, y, z };  // normal of the contour / vector plane, body axes

struct PlaneConfig {
  PlaneAxis normal = PlaneAxis::z;
  float offset_m = 0.0f;            // position along the normal, body axes
  std::string quantity;
  ColourRange colour_range{};
  float opacity = 0.7f;
  int vector_stride = 0;            // a vector every n lattice points (0: none)
  float vector_length_m = 0.0f;     // length at colour_range.max (0: 2.5 lattice spacings x stride)
};

// The scenario's spellings to the viewer's types (the loader has checked them).
[[nodiscard]] inline CameraMode camera_mode(std::string_view name) {
  return name == "side" ? CameraMode::side : name == "top" ? CameraMode::top : CameraMode::chase;
}
[[nodiscard]] inline PlaneAxis plane_axis(std::string_view name) {
  return name == "x" ? PlaneAxis::x : name == "y" ? PlaneAxis::y : name == "none" ? PlaneAxis::none : PlaneAxis::z;
}
[[nodiscard]] inline IsoLayerConfig iso_layer(const scenario::ViewerIsoSurface& s) {
  IsoLayerConfig layer;
  layer.quantity = s.quantity;
  layer.value = static_cast<float>(s.value);
  layer.colour_by = s.colour_by;
  layer.colour_range = {static_cast<float>(s.colour_range[0]), static_cast<float>(s.colour_range[1])};
  layer.opacity = static_cast<float>(s.opacity);
  return layer;
}
[[nodiscard]] inline std::vector<IsoLayerConfig> iso_layers(const std::vector<scenario::ViewerIsoSurface>& surfaces) {
  std::vector<IsoLayerConfig> out;
  for (const scenario::ViewerIsoSurface& s : surfaces) out.push_back(iso_layer(s));
  return out;
}
[[nodiscard]] inline PlaneConfig plane_config(const scenario::ViewerPlane& p) {
  PlaneConfig c;
  c.normal = plane_axis(p.normal);
  c.offset_m = static_cast<float>(p.offset_m);
  c.quantity = p.quantity;
  c.colour_range = {static_cast<float>(p.colour_range[0]), static_cast<float>(p.colour_range[1])};
  c.vector_stride = p.vector_stride;
  return c;
}

// The scenario's defaults, for the members below.
inline const scenario::ViewerSettings& default_settings() {
  static const scenario::ViewerSettings defaults{};
  return defaults;
}

struct ViewerConfig {
  int width = default_settings().width;
  int height = default_settings().height;
  int msaa_samples = 0;             // 4 smooths edges, at four times the fill cost on llvmpipe
  double fps = default_settings().fps;
  std::string codec = default_settings().codec;
  std::string video_file = "flight.mp4";  // relative: inside --out
  bool video = true;
  int render_every = default_settings().render_every;  // render every K-th complete field (K)
  CameraMode camera = camera_mode(default_settings().camera);
  double camera_distance_m = default_settings().camera_distance_m;  // 0: 3 x the aircraft's size
  std::vector<IsoLayerConfig> iso_layers = viewer::iso_layers(default_settings().iso_surfaces);
  PlaneConfig plane = plane_config(default_settings().plane);
  double chart_window_s = default_settings().chart_window_s;
  bool hud = default_settings().hud;
  int live_port = default_settings().live_port;  // 0: no live page
  std::string live_bind = "127.0.0.1";
  double max_lag_s = 2.0;           // a complete field older than this behind the newest is dropped
};

}  // namespace flightsim::viewer
