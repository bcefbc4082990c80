# SPDX-License-Identifier: MIT
add_library(flightsim_util STATIC log.cpp process_options.cpp step_csv.cpp stop_flag.cpp)
add_library(flightsim::util ALIAS flightsim_util)
target_include_directories(flightsim_util PUBLIC "${PROJECT_SOURCE_DIR}/common")
target_link_libraries(flightsim_util PUBLIC spdlog::spdlog CLI11::CLI11 Threads::Threads PRIVATE flightsim::warnings)
