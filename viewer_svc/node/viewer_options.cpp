// SPDX-License-Identifier: MIT
#include "viewer_svc/node/viewer_options.hpp"

#include <sstream>

namespace flightsim::viewer {
namespace {

std::vector<std::string> split(const std::string& s, char by) {
  std::vector<std::string> parts;
  std::stringstream in(s);
  for (std::string part; std::getline(in, part, by);) parts.push_back(part);
  return parts;
}

float number(const std::string& s, const std::string& flag) {
  try {
    std::size_t used = 0;
    const float v = std::stof(s, &used);
    if (used == s.size()) return v;
  } catch (const std::exception&) {
  }
  throw CLI::ValidationError(flag, "'" + s + "' is not a number");
}

}  // namespace

void add_viewer_options(CLI::App& app, ViewerConfig& c, ViewerOptionText& t) {
  app.add_option("--width", c.width, "frame width in pixels")->capture_default_str()->check(CLI::Range(16, 8192));
  app.add_option("--height", c.height, "frame height in pixels")->capture_default_str()->check(CLI::Range(16, 8192));
  app.add_option("--fps", c.fps, "video frame rate")->capture_default_str()->check(CLI::PositiveNumber);
  app.add_option("--codec", c.codec, "video fourcc (avc1: H.264; mp4v, MJPG, ...)")->capture_default_str();
  app.add_option("--video", c.video_file, "video file (relative: inside --out)")->capture_default_str();
  app.add_flag("!--no-video", c.video, "write no video");
  app.add_option("--every", c.render_every, "draw every K-th complete field")->capture_default_str()->check(CLI::PositiveNumber);
  app.add_option("--camera", t.camera, "chase, side or top")->capture_default_str()->check(CLI::IsMember({"chase", "side", "top"}));
  app.add_option("--camera-distance", c.camera_distance_m, "camera distance in m (0: 3 x reference length)")->capture_default_str();
  app.add_option("--iso", t.iso,
                 "isosurface quantity=value[,colour_by[,min,max[,opacity]]], repeatable; replaces the scenario's "
                 "(viewer.iso_surfaces)");
  app.add_option("--plane", t.plane, "contour and vector plane normal: x, y, z or none")->capture_default_str()->check(CLI::IsMember({"x", "y", "z", "none"}));
  app.add_option("--plane-offset", c.plane.offset_m, "plane position along its normal, body axes, m")->capture_default_str();
  app.add_option("--plane-quantity", c.plane.quantity, "quantity on the plane")->capture_default_str();
  app.add_option("--plane-range", t.plane_range, "colour range min,max of the plane (default: the scenario's)");
  app.add_option("--vector-stride", c.plane.vector_stride, "a velocity vector every n lattice points (0: none)")->capture_default_str();
  app.add_option("--chart-window", c.chart_window_s, "strip chart window, s")->capture_default_str();
  app.add_flag("!--no-hud", c.hud, "no HUD text and strip charts");
  app.add_option("--msaa", c.msaa_samples, "multisample anti-aliasing samples (0, 2, 4)")->capture_default_str();
  app.add_option("--live-port", c.live_port, "serve the live page on this port (0: off)")->capture_default_str();
  app.add_option("--live-bind", c.live_bind, "address the live page listens on")->capture_default_str();
  app.add_option("--max-lag", c.max_lag_s, "unused until the launcher paces the viewer")->capture_default_str();
  app.add_option("--egl", t.egl, "EGL platform: auto, surfaceless or device")->capture_default_str()->check(CLI::IsMember({"auto", "surfaceless", "device"}));
}

void finish_viewer_options(const ViewerOptionText& t, ViewerConfig& c, EglPlatform& platform) {
  c.camera = camera_mode(t.camera);
  c.plane.normal = plane_axis(t.plane);
  platform = t.egl == "surfaceless" ? EglPlatform::surfaceless : t.egl == "device" ? EglPlatform::device : EglPlatform::automatic;
  if (!t.plane_range.empty()) {
    const auto parts = split(t.plane_range, ',');
    if (parts.size() != 2) throw CLI::ValidationError("--plane-range", "expected min,max");
    c.plane.colour_range = {number(parts[0], "--plane-range"), number(parts[1], "--plane-range")};
  }
  if (t.iso.empty()) return;
  c.iso_layers.clear();
  for (const std::string& spec : t.iso) {
    const auto eq = spec.find('=');
    if (eq == std::string::npos || eq == 0) throw CLI::ValidationError("--iso", "'" + spec + "': expected quantity=value[,colour_by[,min,max[,opacity]]]");
    IsoLayerConfig layer;
    layer.quantity = spec.substr(0, eq);
    const auto parts = split(spec.substr(eq + 1), ',');
    if (parts.empty() || parts.size() == 3 || parts.size() > 5) throw CLI::ValidationError("--iso", "'" + spec + "': expected quantity=value[,colour_by[,min,max[,opacity]]]");
    layer.value = number(parts[0], "--iso");
    if (parts.size() >= 2) layer.colour_by = parts[1];
    if (parts.size() >= 4) layer.colour_range = {number(parts[2], "--iso"), number(parts[3], "--iso")};
    if (parts.size() == 5) layer.opacity = number(parts[4], "--iso");
    c.iso_layers.push_back(layer);
  }
}

void apply_scenario_viewer(const scenario::ViewerSettings& v, const CLI::App& app, ViewerConfig& c) {
  const auto unset = [&](const char* flag) { return app.count(flag) == 0; };
  if (unset("--width")) c.width = v.width;
  if (unset("--height")) c.height = v.height;
  if (unset("--fps")) c.fps = v.fps;
  if (unset("--codec")) c.codec = v.codec;
  if (unset("--every")) c.render_every = v.render_every;
  if (unset("--camera")) c.camera = camera_mode(v.camera);
  if (unset("--camera-distance")) c.camera_distance_m = v.camera_distance_m;
  if (unset("--iso")) c.iso_layers = iso_layers(v.iso_surfaces);
  if (unset("--plane")) c.plane.normal = plane_axis(v.plane.normal);
  if (unset("--plane-offset")) c.plane.offset_m = static_cast<float>(v.plane.offset_m);
  if (unset("--plane-quantity")) c.plane.quantity = v.plane.quantity;
  if (unset("--plane-range"))
    c.plane.colour_range = {static_cast<float>(v.plane.colour_range[0]), static_cast<float>(v.plane.colour_range[1])};
  if (unset("--vector-stride")) c.plane.vector_stride = v.plane.vector_stride;
  if (unset("--chart-window")) c.chart_window_s = v.chart_window_s;
  if (unset("--no-hud")) c.hud = v.hud;
  if (unset("--live-port")) c.live_port = v.live_port;
}

}  // namespace flightsim::viewer
