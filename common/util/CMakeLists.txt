# SPDX-License-Identifier: MIT
add_library(flightsim_util STATIC checkpoint_file.cpp log.cpp process_options.cpp step_csv.cpp stop_flag.cpp)
add_library(flightsim::util ALIAS flightsim_util)
target_include_directories(flightsim_util PUBLIC "${PROJECT_SOURCE_DIR}/common")
target_link_libraries(flightsim_util PUBLIC flightsim::geometry spdlog::spdlog CLI11::CLI11 Threads::Threads PRIVATE flightsim::warnings)
