# SPDX-License-Identifier: MIT
# The project's one 3-vector (geometry/vec3.hpp), header-only: the scenario, the mesh generator,
# the solver's kernels and the viewer all speak it, so no code converts between vector types.
add_library(flightsim_geometry INTERFACE)
add_library(flightsim::geometry ALIAS flightsim_geometry)
target_include_directories(flightsim_geometry INTERFACE "${PROJECT_SOURCE_DIR}/common")
target_compile_features(flightsim_geometry INTERFACE cxx_std_20)
