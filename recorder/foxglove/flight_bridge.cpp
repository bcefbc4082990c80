// SPDX-License-Identifier: MIT
#include "flight_bridge.hpp"

#include <algorithm>
#include <cmath>

#include <spdlog/spdlog.h>

#include "bus/cdr_decode.hpp"
#include "bus/cdr_step.hpp"
#include "scene_json.hpp"
#include "viewer_svc/node/msg_convert.hpp"

namespace flightsim::foxglove {

namespace {

std::uint64_t to_ns(double seconds) { return seconds > 0.0 ? static_cast<std::uint64_t>(std::llround(seconds * 1e9)) : 0; }

viewer::ViewerConfig bridge_view() {
  viewer::ViewerConfig c;
  c.hud = false;  // the HUD and charts are the video's; Foxglove has its own panels
  return c;
}

// Without a field stream, the scene follows the state at about 10 Hz of simulated time.
constexpr double scene_interval_s = 0.1;

}  // namespace

FlightBridge::FlightBridge(FoxgloveServer& server, double dt_s) : server_(server), dt_s_(dt_s), builder_(bridge_view()) {
  scene_channel_ = server_.add_channel({scene_topic, "json", scene_update_schema_name, scene_update_json_schema(), "jsonschema"},
                                       /*latched=*/true);
  transforms_channel_ = server_.add_channel(
      {transforms_topic, "json", frame_transforms_schema_name, frame_transforms_json_schema(), "jsonschema"}, true);
  aircraft_channel_ = server_.add_channel({aircraft_topic, "json", scene_update_schema_name, scene_update_json_schema(), "jsonschema"},
                                          true);
}

std::uint32_t FlightBridge::add_topic(const std::string& dds_type_name, const ChannelSpec& channel) {
  Topic t;
  const std::string prefix = "flightsim::msg::dds_::";
  if (dds_type_name == prefix + "RunInfo_") t.kind = Kind::run_info;
  else if (dds_type_name == prefix + "SurfaceMesh_") t.kind = Kind::surface_mesh;
  else if (dds_type_name == prefix + "State_") t.kind = Kind::state;
  else if (dds_type_name == prefix + "RotorCmd_") t.kind = Kind::rotor_cmd;
  else if (dds_type_name == prefix + "FieldSlice_") t.kind = Kind::field_slice;
  t.stepped = bus::has_step_field(dds_type_name);
  // The once-only messages reach clients that subscribe later.
  t.channel = server_.add_channel(channel, t.kind == Kind::run_info || t.kind == Kind::surface_mesh);
  topics_.push_back(t);
  return static_cast<std::uint32_t>(topics_.size() - 1);
}

std::uint64_t FlightBridge::stamp(const Topic& t, std::span<const std::uint8_t> cdr) const {
  if (t.stepped && dt_s_ > 0.0) {
    const std::int64_t step = bus::step_of(cdr);
    if (step >= 0 && step < (std::int64_t{1} << 40)) return to_ns(static_cast<double>(step) * dt_s_);
  }
  return now_ns_;
}

void FlightBridge::on_message(std::uint32_t topic, std::span<const std::uint8_t> cdr) {
  if (topic >= topics_.size()) return;
  const Topic& t = topics_[topic];
  ++stats_.messages;
  if (t.kind == Kind::state) {
    msg::State s;
    if (bus::decode_cdr(cdr, s)) {
      now_ns_ = to_ns(s.time_s());
      server_.publish(t.channel, now_ns_, cdr);
      const viewer::BodySample body = viewer::from_msg(s);
      history_.add(body);
      // JSON only for someone: a bridge nobody watches costs the flight little.
      if (server_.has_subscribers(transforms_channel_)) {
        const std::string tf = frame_transforms_json(body, now_ns_);
        server_.publish(transforms_channel_, now_ns_, {reinterpret_cast<const std::uint8_t*>(tf.data()), tf.size()});
      }
      server_.broadcast_time(now_ns_);
      // A field waiting for this state, or (no field stream) the scene at its interval.
      if (auto it = waiting_fields_.find(s.step()); it != waiting_fields_.end()) {
        publish_scene(s.step(), &it->second);
        waiting_fields_.erase(waiting_fields_.begin(), std::next(it));
      } else if (!field_stream_) {
        const std::int64_t every = dt_s_ > 0.0 ? std::max<std::int64_t>(1, std::llround(scene_interval_s / dt_s_)) : 5;
        if (last_scene_step_ < 0 || s.step() - last_scene_step_ >= every) publish_scene(s.step(), nullptr);
      }
      return;
    }
    ++stats_.undecodable;
  }
  server_.publish(t.channel, stamp(t, cdr), cdr);
  take(t.kind, cdr);
}

void FlightBridge::take(Kind kind, std::span<const std::uint8_t> cdr) {
  bool ok = true;
  switch (kind) {
    case Kind::run_info: {
      msg::RunInfo info;
      if ((ok = bus::decode_cdr(cdr, info))) {
        dt_s_ = info.dt_s();
        rotors_ = viewer::rotors_from_msg(info);
        run_info_ = std::move(info);
      }
      break;
    }
    case Kind::surface_mesh: {
      msg::SurfaceMesh m;
      if ((ok = bus::decode_cdr(cdr, m))) {
        surface_ = viewer::from_msg(m);
        aircraft_sent_ = false;
        aircraft_turns_ = std::any_of(surface_->parts.begin(), surface_->parts.end(),
                                      [&](const std::string& p) { return viewer::rotor_of_part(p, rotors_) >= 0; });
      }
      break;
    }
    case Kind::rotor_cmd: {
      msg::RotorCmd c;
      if ((ok = bus::decode_cdr(cdr, c))) history_.add(viewer::from_msg(c), rotors_);
      break;
    }
    case Kind::field_slice: {
      field_stream_ = true;
      // A field is only for the scene: unwatched, its blocks are not even decoded.
      if (!server_.has_subscribers(scene_channel_) && !server_.has_subscribers(aircraft_channel_)) break;
      msg::FieldSlice f;
      if (!(ok = bus::decode_cdr(cdr, f))) break;
      try {
        if (std::optional<viewer::CompleteField> field = assembler_.add(f)) {
          assembler_.drop_before(field->step);
          const std::int64_t step = field->step;
          if (history_.body_at(step) != nullptr) publish_scene(step, &*field);
          else waiting_fields_.emplace(step, std::move(*field));
          // A state that never comes (a lost sample) must not hold fields without end.
          while (waiting_fields_.size() > 4) waiting_fields_.erase(waiting_fields_.begin());
        }
      } catch (const std::invalid_argument& e) {
        spdlog::warn("foxglove bridge: field slice refused: {}", e.what());
      }
      break;
    }
    default:
      break;
  }
  if (!ok) ++stats_.undecodable;
}

void FlightBridge::publish_scene(std::int64_t step, const viewer::CompleteField* field) {
  const viewer::BodySample* body = history_.body_at(step);
  if (body == nullptr) return;
  last_scene_step_ = step;
  const bool want_scene = server_.has_subscribers(scene_channel_);
  const bool want_aircraft = server_.has_subscribers(aircraft_channel_) && (!aircraft_sent_ || aircraft_turns_);
  if (!want_scene && !want_aircraft) return;  // the isosurfaces are the bridge's dearest work
  const viewer::SceneInputs in = viewer::scene_inputs(step, field, history_, rotors_, surface_, run_info_);
  const viewer::SceneFrame frame = builder_.build(in);
  // The contour plane and its vectors are the video's view of the flow; Foxglove gets the
  // isosurfaces (in 3-D, from any side).
  SceneSelection scene{{}, {}, RotorDiscs{&rotors_, history_.rotors_at(step), 0.0}};
  SceneSelection aircraft;
  for (const viewer::DrawMesh& m : frame.meshes) {
    if (m.name == "aircraft") aircraft.meshes.push_back(&m);
    else if (m.name != "plane") scene.meshes.push_back(&m);
  }
  for (const viewer::LineSet& l : frame.lines) {
    if (l.name != "vectors") scene.lines.push_back(&l);
  }
  const std::uint64_t ns = to_ns(body->time_s);
  auto send = [&](std::uint32_t channel, const SceneSelection& what, std::vector<std::string>& previous) {
    std::vector<std::string> ids;
    const std::string json = scene_update_json(what, ns, previous, ids);
    previous = std::move(ids);
    server_.publish(channel, ns, {reinterpret_cast<const std::uint8_t*>(json.data()), json.size()});
    stats_.scene_bytes += json.size();
  };
  if (want_aircraft && !aircraft.meshes.empty()) {
    send(aircraft_channel_, aircraft, aircraft_entities_);
    aircraft_sent_ = true;
  }
  if (want_scene) send(scene_channel_, scene, entities_);
  ++stats_.scenes;
}

void FlightBridge::restart() {
  aircraft_sent_ = false;
  history_ = viewer::FlightHistory(60.0);
  assembler_ = viewer::FieldAssembler();
  waiting_fields_.clear();
  last_scene_step_ = -1;
}

}  // namespace flightsim::foxglove
