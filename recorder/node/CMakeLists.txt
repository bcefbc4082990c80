# SPDX-License-Identifier: MIT
# The recorder's DDS side: raw-CDR subscriptions to whatever is on the bus, replay, CSV export.
add_library(flightsim_recorder_node STATIC
  bus_player.cpp
  load_generator.cpp
  bus_recorder.cpp
  carry_over.cpp
  csv_export.cpp
  project_schemas.cpp
  qos_metadata.cpp
  recorder_bench.cpp
  raw_type.cpp)
add_library(flightsim::recorder_node ALIAS flightsim_recorder_node)
target_include_directories(flightsim_recorder_node PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(flightsim_recorder_node PUBLIC flightsim::mcap flightsim::bus flightsim::msgs
                      fastrtps fastcdr spdlog::spdlog PRIVATE flightsim::warnings)
