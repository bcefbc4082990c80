# SPDX-License-Identifier: MIT
# The mesh naming contract, header-only: meshgen writes the names, the solver reads them.
add_library(flightsim_mesh_naming INTERFACE)
add_library(flightsim::mesh_naming ALIAS flightsim_mesh_naming)
target_include_directories(flightsim_mesh_naming INTERFACE "${PROJECT_SOURCE_DIR}/common")
target_compile_features(flightsim_mesh_naming INTERFACE cxx_std_20)
target_link_libraries(flightsim_mesh_naming INTERFACE flightsim::geometry)
