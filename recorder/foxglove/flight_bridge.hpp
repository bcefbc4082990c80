// SPDX-License-Identifier: MIT
// A run's messages to Foxglove, the same for a live run and a recording: each DDS topic a
// channel with its OMG IDL schema and the CDR bytes as they came, stamped with simulated
// time (a state: its time_s; another lock-step sample: its step times dt; the rest: the
// newest state's time); a Time message after each state; and, made from the same messages
// with the viewer's scene builder, the scene (foxglove.SceneUpdate: each rotor's disc coloured
// by its speed, its blades, the flow's isosurfaces, the ground grid), the aircraft surface on a
// channel of its own (sent once, or with each scene when it has turning rotor parts: it is
// most of the bytes) and the body pose (foxglove.FrameTransforms). One thread calls it.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "flightsim/msg/RunInfo.h"
#include "foxglove_server.hpp"
#include "viewer_svc/node/field_assembler.hpp"
#include "viewer_svc/src/flight_history.hpp"
#include "viewer_svc/src/scene_builder.hpp"

namespace flightsim::foxglove {

inline constexpr const char* scene_topic = "flightsim/scene";
inline constexpr const char* transforms_topic = "flightsim/tf";
inline constexpr const char* aircraft_topic = "flightsim/aircraft";

struct BridgeStats {
  std::uint64_t messages = 0;
  std::uint64_t undecodable = 0;  // project messages whose CDR did not decode (passed on all the same)
  std::uint64_t scenes = 0;
  std::uint64_t scene_bytes = 0;
};

class FlightBridge {
 public:
  // dt_s: the run's step, if known beforehand (the launcher's), for the lock-step samples that
  // come before run_info; run_info's then rules.
  explicit FlightBridge(FoxgloveServer& server, double dt_s = 0.0);

  // A topic of the run, advertised now; the returned id is on_message's.
  std::uint32_t add_topic(const std::string& dds_type_name, const ChannelSpec& channel);
  void on_message(std::uint32_t topic, std::span<const std::uint8_t> cdr);
  // A recording's seek: the scene starts again from the next messages.
  void restart();

  [[nodiscard]] std::uint64_t sim_time_ns() const noexcept { return now_ns_; }
  [[nodiscard]] const BridgeStats& stats() const noexcept { return stats_; }

 private:
  enum class Kind { other, run_info, surface_mesh, state, rotor_cmd, field_slice };
  struct Topic {
    std::uint32_t channel = 0;
    Kind kind = Kind::other;
    bool stepped = false;
  };

  [[nodiscard]] std::uint64_t stamp(const Topic& t, std::span<const std::uint8_t> cdr) const;
  void take(Kind kind, std::span<const std::uint8_t> cdr);  // into the scene's inputs
  void publish_scene(std::int64_t step, const viewer::CompleteField* field);

  FoxgloveServer& server_;
  std::vector<Topic> topics_;
  std::uint32_t scene_channel_ = 0, transforms_channel_ = 0, aircraft_channel_ = 0;
  std::uint64_t now_ns_ = 0;
  double dt_s_ = 0.0;

  std::optional<msg::RunInfo> run_info_;
  std::vector<viewer::RotorGeometry> rotors_;
  std::optional<viewer::AircraftSurface> surface_;
  viewer::FlightHistory history_{60.0};
  viewer::FieldAssembler assembler_;
  std::map<std::int64_t, viewer::CompleteField> waiting_fields_;  // complete, before their state
  bool field_stream_ = false;
  std::int64_t last_scene_step_ = -1;
  viewer::SceneBuilder builder_;
  std::vector<std::string> entities_, aircraft_entities_;
  bool aircraft_sent_ = false;
  bool aircraft_turns_ = false;  // the surface has rotor parts, turned every frame
  BridgeStats stats_;
};

}  // namespace flightsim::foxglove
