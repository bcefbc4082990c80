# SPDX-License-Identifier: MIT
# The flow solver's parameter structs, header-only: the solver takes them, the scenario holds them.
add_library(flightsim_solver_params INTERFACE)
add_library(flightsim::solver_params ALIAS flightsim_solver_params)
target_include_directories(flightsim_solver_params INTERFACE "${PROJECT_SOURCE_DIR}/common")
target_compile_features(flightsim_solver_params INTERFACE cxx_std_20)
