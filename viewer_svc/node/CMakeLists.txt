# SPDX-License-Identifier: MIT
# The viewer pipeline (samples in, frames out) and its two sources: the bus and MCAP recordings.
# Wire samples into the viewer's domain types (no GL, no DDS entities): the Foxglove bridge
# uses them too.
add_library(flightsim_viewer_msg STATIC field_assembler.cpp msg_convert.cpp)
add_library(flightsim::viewer_msg ALIAS flightsim_viewer_msg)
target_link_libraries(flightsim_viewer_msg PUBLIC flightsim::viewer_core flightsim::msgs PRIVATE flightsim::warnings)

add_library(flightsim_viewer_node STATIC
  live_source.cpp
  mcap_source.cpp
  viewer_options.cpp
  viewer_pipeline.cpp)
add_library(flightsim::viewer_node ALIAS flightsim_viewer_node)
target_link_libraries(flightsim_viewer_node PUBLIC flightsim::viewer_msg flightsim::viewer_render flightsim::viewer_live flightsim::msgs
                      flightsim::bus flightsim::util flightsim::mcap flightsim::scenario CLI11::CLI11 spdlog::spdlog
                      PRIVATE flightsim::warnings)
