// SPDX-License-Identifier: MIT
// Foxglove's well-known scene schemas as JSON (https://docs.foxglove.dev/docs/visualization/
// message-schemas): foxglove.SceneUpdate from the viewer's SceneFrame (its meshes as triangle
// lists, its lines as line lists) plus one filled disc per rotor coloured by its speed, and
// foxglove.FrameTransforms for the body pose. Frames: "world" is the project's inertial frame
// (x forward, y up, z starboard), "body" the aircraft's, and "map" a z-up frame above "world"
// (Foxglove's grid and camera are z-up). Coordinates are written to 0.1 mm, colours to 1/1000.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "viewer_svc/src/flight_history.hpp"
#include "viewer_svc/src/scene_frame.hpp"

namespace flightsim::foxglove {

inline constexpr const char* scene_update_schema_name = "foxglove.SceneUpdate";
inline constexpr const char* frame_transforms_schema_name = "foxglove.FrameTransforms";
// JSON Schemas of the two messages' top level (what this bridge writes in them).
[[nodiscard]] std::string scene_update_json_schema();
[[nodiscard]] std::string frame_transforms_json_schema();

struct RotorDiscs {
  const std::vector<viewer::RotorGeometry>* rotors = nullptr;
  const viewer::RotorSample* state = nullptr;  // null: before the first rotor_cmd
  double rpm_full_scale = 0.0;                 // the colour map's top (0: the largest rpm now)
};

// What goes into one SceneUpdate: meshes and line sets of a SceneFrame (each an entity named
// by its name), and the rotor discs if `discs.rotors` is set.
struct SceneSelection {
  std::vector<const viewer::DrawMesh*> meshes;
  std::vector<const viewer::LineSet*> lines;
  RotorDiscs discs;
};

// `previous_entities`: the entity ids of the last update on the same channel, so that those no
// longer drawn are deleted; returns the new ids in `entities`. A uniform colour is written once,
// and the indices of a mesh whose vertices are its triangles' in order are left out.
[[nodiscard]] std::string scene_update_json(const SceneSelection& selection, std::uint64_t timestamp_ns,
                                            const std::vector<std::string>& previous_entities,
                                            std::vector<std::string>& entities);

// map -> world (fixed) and world -> body (the state's pose).
[[nodiscard]] std::string frame_transforms_json(const viewer::BodySample& body, std::uint64_t timestamp_ns);

}  // namespace flightsim::foxglove
