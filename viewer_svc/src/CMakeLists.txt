# SPDX-License-Identifier: MIT
# Pure viewer domain code: lattice, marching cubes, analytic fields. No GL, DDS, clock or threads.
add_library(flightsim_viewer_core STATIC
  camera.cpp
  flight_history.cpp
  scene_builder.cpp
  iso_surface.cpp
  q_criterion.cpp
  marching_cubes_table.cpp)
add_library(flightsim::viewer_core ALIAS flightsim_viewer_core)
target_include_directories(flightsim_viewer_core PUBLIC "${PROJECT_SOURCE_DIR}")
# The picture's settings and defaults are the scenario's (viewer_config.hpp).
target_link_libraries(flightsim_viewer_core PUBLIC flightsim::geometry flightsim::scenario PRIVATE flightsim::warnings)
