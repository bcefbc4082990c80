# SPDX-License-Identifier: MIT
# The project's body frames: Euler angles in its axes (DESIGN §4), shared by dynamics, control
# and the viewer. Eigen only.
add_library(flightsim_frames STATIC euler_angles.cpp)
add_library(flightsim::frames ALIAS flightsim_frames)
target_include_directories(flightsim_frames PUBLIC "${PROJECT_SOURCE_DIR}/common")
target_link_libraries(flightsim_frames PUBLIC Eigen3::Eigen PRIVATE flightsim::warnings)
