# SPDX-License-Identifier: MIT
# The viewer pipeline (samples in, frames out) and its two sources: the bus and MCAP recordings.
add_library(flightsim_viewer_node STATIC
  field_assembler.cpp
  live_source.cpp
  mcap_source.cpp
  msg_convert.cpp
  viewer_options.cpp
  viewer_pipeline.cpp)
add_library(flightsim::viewer_node ALIAS flightsim_viewer_node)
target_link_libraries(flightsim_viewer_node PUBLIC flightsim::viewer_render flightsim::viewer_live flightsim::msgs
                      flightsim::bus flightsim::util flightsim::mcap flightsim::scenario CLI11::CLI11 spdlog::spdlog
                      PRIVATE flightsim::warnings)
