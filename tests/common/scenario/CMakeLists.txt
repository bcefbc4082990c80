# SPDX-License-Identifier: MIT
flightsim_add_gtest(test_scenario
  SOURCES
    test_edit_distance.cpp
    test_load_configs.cpp
    test_unit_conversion.cpp
    test_round_trip.cpp test_viewer_section.cpp test_output_section.cpp test_solver_section.cpp
    test_scenario_errors.cpp
    test_aircraft_errors.cpp
    test_check_scenario_cli.cpp
    test_mission_errors.cpp
    test_overrides.cpp
  LIBS flightsim::scenario)
target_compile_definitions(test_scenario PRIVATE
  FLIGHTSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  FLIGHTSIM_CHECK_SCENARIO="$<TARGET_FILE:flightsim_check_scenario>")
add_dependencies(test_scenario flightsim_check_scenario)
