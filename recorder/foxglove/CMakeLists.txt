# SPDX-License-Identifier: MIT
# The Foxglove WebSocket bridge (issue 24): the protocol (pure), the WebSocket server
# (Boost.Beast), the run's messages and scene as Foxglove channels, the recording player.
add_library(flightsim_foxglove STATIC
  foxglove_protocol.cpp
  ws_server.cpp
  foxglove_server.cpp
  scene_json.cpp
  flight_bridge.cpp
  foxglove_sink.cpp
  recording_player.cpp)
add_library(flightsim::foxglove ALIAS flightsim_foxglove)
target_include_directories(flightsim_foxglove PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(flightsim_foxglove PUBLIC flightsim::recorder_node flightsim::viewer_msg flightsim::viewer_core
                      flightsim::mcap flightsim::bus flightsim::msgs nlohmann_json::nlohmann_json Boost::headers
                      Threads::Threads spdlog::spdlog PRIVATE flightsim::warnings)
