// SPDX-License-Identifier: MIT
// Everything one video frame shows, as plain data: the renderer (render/) draws it and
// knows nothing of fields, rotors or messages; the scene builder makes it from them. The
// same inputs give the same SceneFrame, and the same SceneFrame the same pixels.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "viewer_svc/src/camera.hpp"
#include "viewer_svc/src/colour_map.hpp"

namespace flightsim::viewer {

// Triangles with per-vertex normals and colours (RGB in [0, 1]), in body axes unless
// `inertial` is set.
struct DrawMesh {
  std::string name;            // what it shows: aircraft, isosurface_<k>, plane (for other sinks)
  std::vector<float> positions;
  std::vector<float> normals;
  std::vector<float> colours;
  std::vector<std::uint32_t> indices;
  float opacity = 1.0f;        // < 1: drawn after the opaque meshes, blended, no depth writes
  bool lit = true;             // false: colours as they are (contour planes)
  bool inertial = false;
};

// Line segments (two points each) with per-point colours.
struct LineSet {
  std::string name;            // ground, vectors, rotor_discs
  std::vector<float> positions;
  std::vector<float> colours;
  bool inertial = false;
};

struct ColourBar {
  std::string label;
  ColourRange range;
};

struct StripChart {
  std::string title;
  std::string unit;
  double t_begin_s = 0.0, t_end_s = 1.0;
  struct Series {
    std::string name;
    Rgb colour;
    std::vector<double> t_s, value;
  };
  std::vector<Series> series;
};

struct SceneFrame {
  std::int64_t step = 0;
  Vec3 body_position_m{};
  Quat body_attitude{};
  Camera camera;
  Rgb background{0.08f, 0.09f, 0.12f};
  Vec3 light_direction{0.3, 1.0, 0.2};  // towards the light, inertial axes
  std::vector<DrawMesh> meshes;
  std::vector<LineSet> lines;
  std::vector<std::string> hud_lines;
  std::vector<ColourBar> colour_bars;
  std::vector<StripChart> charts;
};

}  // namespace flightsim::viewer
