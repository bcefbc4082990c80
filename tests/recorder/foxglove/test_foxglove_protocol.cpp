// SPDX-License-Identifier: MIT
// The Foxglove protocol and scene as data (issue 24): binary frames byte by byte, client
// requests parsed or refused with the reason, the scene's JSON read back, and a port in use.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include <nlohmann/json.hpp>

#include "foxglove_protocol.hpp"
#include "scene_json.hpp"
#include "ws_server.hpp"

namespace fg = flightsim::foxglove;
using nlohmann::json;

namespace {

std::uint64_t read_u64(const std::vector<std::uint8_t>& b, std::size_t at) {
  std::uint64_t v = 0;
  for (int i = 7; i >= 0; --i) v = (v << 8) | b[at + static_cast<std::size_t>(i)];
  return v;
}

std::string refusal(std::string_view text) {
  try {
    (void)fg::parse_client_request(text);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "accepted";
}

}  // namespace

TEST(FoxgloveProtocol, MessageDataFrameIsOpcodeSubscriptionTimestampPayloadLittleEndian) {
  const std::vector<std::uint8_t> payload{0xde, 0xad, 0xbe};
  const auto f = fg::message_data_frame(0x01020304u, 0x1122334455667788ull, payload);
  ASSERT_EQ(f.size(), 1u + 4u + 8u + 3u);
  EXPECT_EQ(f[0], 1);
  EXPECT_EQ(f[1], 0x04);
  EXPECT_EQ(f[4], 0x01);
  EXPECT_EQ(read_u64(f, 5), 0x1122334455667788ull);
  EXPECT_EQ(f[13], 0xde);
  EXPECT_EQ(f[15], 0xbe);
  const auto t = fg::time_frame(4'990'000'000ull);
  ASSERT_EQ(t.size(), 9u);
  EXPECT_EQ(t[0], 2);
  EXPECT_EQ(read_u64(t, 1), 4'990'000'000ull);
}

TEST(FoxgloveProtocol, ClientRequestsParse) {
  const auto sub = std::get<fg::Subscribe>(
      fg::parse_client_request(R"({"op":"subscribe","subscriptions":[{"id":7,"channelId":3},{"id":8,"channelId":4}]})"));
  ASSERT_EQ(sub.subscriptions.size(), 2u);
  EXPECT_EQ(sub.subscriptions[1], (std::pair<std::uint32_t, std::uint32_t>{8, 4}));
  const auto un = std::get<fg::Unsubscribe>(fg::parse_client_request(R"({"op":"unsubscribe","subscriptionIds":[7]})"));
  EXPECT_EQ(un.subscription_ids, std::vector<std::uint32_t>{7});
  const auto set = std::get<fg::SetParameters>(fg::parse_client_request(
      R"({"op":"setParameters","id":"s1","parameters":[{"name":"playback.seek_s","value":6,"type":"float64"}]})"));
  EXPECT_EQ(set.id, "s1");
  EXPECT_EQ(set.values.at("playback.seek_s").get<double>(), 6.0);
  const auto get = std::get<fg::GetParameters>(fg::parse_client_request(R"({"op":"getParameters","parameterNames":["a"]})"));
  EXPECT_EQ(get.names, std::vector<std::string>{"a"});
  EXPECT_EQ(std::get<fg::Unsupported>(fg::parse_client_request(R"({"op":"advertise","channels":[]})")).op, "advertise");
}

TEST(FoxgloveProtocol, MalformedRequestsAreRefusedWithTheReason) {
  EXPECT_EQ(refusal("this is not JSON"), "not JSON");
  EXPECT_EQ(refusal("[1, 2]"), "a JSON array, expected an object");
  EXPECT_EQ(refusal(R"({"subscriptions":[]})"), "no \"op\" field");
  EXPECT_EQ(refusal(R"({"op":"subscribe","subscriptions":[{"id":"one","channelId":1}]})"),
            "\"id\" is string, expected an unsigned integer");
  EXPECT_EQ(refusal(R"({"op":"subscribe","subscriptions":[{"id":4294967296,"channelId":1}]})"), "\"id\" exceeds 32 bits");
  EXPECT_EQ(refusal(R"({"op":"unsubscribe","subscriptionIds":[-1]})"), "a subscription id is not a 32-bit unsigned integer");
  EXPECT_EQ(refusal(R"({"op":"subscribe","subscriptions":{}})"), "\"subscriptions\" is object, expected an array");
}

TEST(FoxgloveProtocol, ServerMessagesAreTheSpecsJson) {
  const json info = json::parse(fg::server_info_json({"flightsim x", {"time"}, {{"dt_s", "0.02"}}}));
  EXPECT_EQ(info["op"], "serverInfo");
  EXPECT_EQ(info["capabilities"], json::array({"time"}));
  EXPECT_EQ(info["metadata"]["dt_s"], "0.02");
  const json adv = json::parse(fg::advertise_json({{5, {"rt/flightsim/state", "cdr", "flightsim::msg::State", "module m {};", "omgidl"}}}));
  EXPECT_EQ(adv["channels"][0]["id"], 5);
  EXPECT_EQ(adv["channels"][0]["schemaEncoding"], "omgidl");
  const json pv = json::parse(fg::parameter_values_json({{"playback.speed", 2.0}, {"playback.paused", true}}, "q"));
  EXPECT_EQ(pv["id"], "q");
  EXPECT_EQ(pv["parameters"][1]["type"], "float64");  // speed (sorted after paused)
  EXPECT_FALSE(pv["parameters"][0].contains("type"));
}

TEST(FoxgloveScene, SceneUpdateHoldsTheMeshesLinesAndDiscsAndDeletesWhatWent) {
  flightsim::viewer::DrawMesh mesh;
  mesh.name = "isosurface_q_1";
  mesh.positions = {0.f, 0.f, 0.f, 1.23456f, 0.f, 0.f, 0.f, 1.f, 0.f};
  mesh.colours = {1.f, 0.f, 0.f, 0.f, 1.f, 0.f, 0.f, 0.f, 1.f};
  mesh.indices = {0, 1, 2};
  mesh.opacity = 0.5f;
  flightsim::viewer::LineSet lines;
  lines.name = "ground";
  lines.inertial = true;
  lines.positions = {0.f, 0.f, 0.f, 1.f, 1.f, 1.f};
  lines.colours = {1.f, 1.f, 1.f, 1.f, 1.f, 1.f};
  std::vector<flightsim::viewer::RotorGeometry> rotors(2);
  rotors[0].radius_m = rotors[1].radius_m = 0.5;
  rotors[1].hub_body_m = {1.0, 0.0, 0.0};
  flightsim::viewer::RotorSample state;
  state.rpm = {1000.0, 2000.0};
  state.stopped = {false, false};
  std::vector<std::string> ids;
  const json j = json::parse(
      fg::scene_update_json({{&mesh}, {&lines}, {&rotors, &state, 0.0}}, 1'500'000'000ull, {"isosurface_q_1", "old"}, ids));
  EXPECT_EQ(ids, (std::vector<std::string>{"isosurface_q_1", "ground", "rotor_disc_fill"}));
  ASSERT_EQ(j["entities"].size(), 3u);
  const json& m = j["entities"][0];
  EXPECT_EQ(m["frame_id"], "body");
  EXPECT_EQ(m["timestamp"], (json{{"sec", 1}, {"nsec", 500'000'000}}));
  EXPECT_EQ(m["triangles"][0]["points"].size(), 3u);
  EXPECT_EQ(m["triangles"][0]["colors"].size(), 3u);
  EXPECT_DOUBLE_EQ(m["triangles"][0]["points"][1]["x"].get<double>(), 1.2346);  // to 0.1 mm
  EXPECT_DOUBLE_EQ(m["triangles"][0]["colors"][0]["a"].get<double>(), 0.5);
  EXPECT_TRUE(m["triangles"][0]["indices"].empty());  // 0, 1, 2: the points in threes
  EXPECT_EQ(j["entities"][1]["frame_id"], "world");
  EXPECT_EQ(j["entities"][1]["lines"][0]["type"], 2);
  const json& discs = j["entities"][2]["triangles"][0];
  EXPECT_EQ(discs["points"].size(), 2u * 25u);   // hub and 24 rim points each
  EXPECT_EQ(discs["indices"].size(), 2u * 24u * 3u);
  // Coloured by speed: the faster rotor at the map's top (red), the slower one in between.
  EXPECT_GT(discs["colors"][25]["r"].get<double>(), 0.8);
  EXPECT_LT(discs["colors"][0]["r"].get<double>(), discs["colors"][25]["r"].get<double>());
  ASSERT_EQ(j["deletions"].size(), 1u);
  EXPECT_EQ(j["deletions"][0]["id"], "old");
}

TEST(FoxgloveScene, AUniformColourIsWrittenOnceAndIndicesOutOfOrderKept) {
  flightsim::viewer::DrawMesh mesh;
  mesh.name = "aircraft";
  mesh.positions = {0.f, 0.f, 0.f, 1.f, 0.f, 0.f, 0.f, 1.f, 0.f, 1.f, 1.f, 0.f};
  mesh.colours = {0.5f, 0.5f, 0.5f, 0.5f, 0.5f, 0.5f, 0.5f, 0.5f, 0.5f, 0.5f, 0.5f, 0.5f};
  mesh.indices = {0, 1, 2, 1, 3, 2};
  std::vector<std::string> ids;
  const json t = json::parse(fg::scene_update_json({{&mesh}, {}, {}}, 0, {}, ids))["entities"][0]["triangles"][0];
  EXPECT_TRUE(t["colors"].empty());
  EXPECT_DOUBLE_EQ(t["color"]["g"].get<double>(), 0.5);
  EXPECT_EQ(t["indices"], json::array({0, 1, 2, 1, 3, 2}));
}

TEST(FoxgloveScene, TransformsPutTheInertialUpAlongTheMapsZAndTheBodyAtItsPose) {
  flightsim::viewer::BodySample body;
  body.position_m = {1.0, 2.0, 3.0};
  body.attitude = {std::cos(0.25), 0.0, std::sin(0.25), 0.0};
  const json j = json::parse(fg::frame_transforms_json(body, 20'000'000ull));
  ASSERT_EQ(j["transforms"].size(), 2u);
  const json& q = j["transforms"][0]["rotation"];
  // v' = q v q* for v = (0, 1, 0) with q = (w, x, 0, 0): (0, w² - x², 2wx).
  const double w = q["w"], x = q["x"];
  EXPECT_NEAR(w * w - x * x, 0.0, 1e-9);
  EXPECT_NEAR(2.0 * w * x, 1.0, 1e-9);
  EXPECT_EQ(j["transforms"][1]["child_frame_id"], "body");
  EXPECT_DOUBLE_EQ(j["transforms"][1]["translation"]["z"].get<double>(), 3.0);
  EXPECT_NEAR(j["transforms"][1]["rotation"]["y"].get<double>(), std::sin(0.25), 1e-9);
}

namespace {
struct NoClients final : fg::WsHandler {
  void on_open(fg::ClientId) override {}
  void on_text(fg::ClientId, std::string_view) override {}
  void on_binary(fg::ClientId, std::span<const std::uint8_t>) override {}
  void on_close(fg::ClientId) override {}
};
}  // namespace

TEST(FoxgloveServer, APortInUseIsRefusedByName) {
  NoClients handler;
  fg::WsServer first({"127.0.0.1", 0, "foxglove.websocket.v1"}, handler);
  const int port = first.port();
  ASSERT_GT(port, 0);
  try {
    fg::WsServer second({"127.0.0.1", port, "foxglove.websocket.v1"}, handler);
    FAIL() << "a second server bound port " << port;
  } catch (const fg::PortInUse& e) {
    EXPECT_NE(std::string(e.what()).find("port " + std::to_string(port) + " on 127.0.0.1"), std::string::npos) << e.what();
  }
}
