# SPDX-License-Identifier: MIT
add_executable(recorder main.cpp record_command.cpp bridge_command.cpp)
target_link_libraries(recorder PRIVATE flightsim::recorder_node flightsim::foxglove flightsim::mcap flightsim::bus flightsim::util
                      CLI11::CLI11 spdlog::spdlog flightsim::warnings)
