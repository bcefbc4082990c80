# SPDX-License-Identifier: MIT
# The scenario schema (scenario.hpp), its one loader and the resolved-YAML writer. Only this
# library sees YAML: yaml-cpp stays private, consumers get the typed tree.
add_library(flightsim_scenario STATIC
  load_scenario.cpp
  scenario_error.cpp
  to_resolved_yaml.cpp
  detail/apply_overrides.cpp
  detail/edit_distance.cpp
  detail/read_aircraft.cpp
  detail/read_mission.cpp
  detail/read_sections.cpp
  detail/read_viewer.cpp
  detail/yaml_reader.cpp)
add_library(flightsim::scenario ALIAS flightsim_scenario)
target_include_directories(flightsim_scenario PUBLIC "${PROJECT_SOURCE_DIR}/common")
target_link_libraries(flightsim_scenario PUBLIC flightsim::geometry flightsim::solver_params PRIVATE yaml-cpp Eigen3::Eigen flightsim::warnings)

# flightsim_check_scenario FILE: validate a scenario, print it resolved (exit 0) or the issues (exit 2).
add_executable(flightsim_check_scenario check_scenario_main.cpp)
target_link_libraries(flightsim_check_scenario PRIVATE flightsim::scenario flightsim::warnings)
