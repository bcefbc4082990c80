# SPDX-License-Identifier: MIT
add_executable(viewer_svc main.cpp)
target_link_libraries(viewer_svc PRIVATE flightsim_viewer_node flightsim::scenario flightsim::bus flightsim::warnings)
add_executable(bench_viewer bench_viewer.cpp)
target_link_libraries(bench_viewer PRIVATE flightsim::viewer_render CLI11::CLI11 flightsim::warnings)
