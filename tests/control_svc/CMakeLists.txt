# SPDX-License-Identifier: MIT
# control_svc domain tests: mixing, the laws and the mission, flown in-process against the
# fixture's rotor-force model (closed_loop_sim.hpp). No DDS.
flightsim_add_gtest(test_control
  SOURCES
    test_mixing.cpp
    test_octorotor_hover.cpp
    test_rotor_stop.cpp
    test_mission.cpp
    test_tiltrotor.cpp
    test_force_model.cpp
    test_plot.cpp
  LIBS flightsim::control flightsim::dynamics flightsim::scenario flightsim_fixture_load flightsim_plot_lib)
target_include_directories(test_control PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
target_compile_definitions(test_control PRIVATE FLIGHTSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The demo-like mission through the real launcher, MPI ranks and DDS on loopback.
flightsim_add_gtest(test_demo_flight_integration
  SOURCES test_demo_flight.cpp ${PROJECT_SOURCE_DIR}/tests/integration/run_helpers.cpp
  LIBS flightsim::control flightsim::dynamics flightsim::bus flightsim::scenario flightsim::util flightsim_plot_lib
  LABELS integration)
target_include_directories(test_demo_flight_integration PRIVATE
  "${CMAKE_CURRENT_SOURCE_DIR}" "${PROJECT_SOURCE_DIR}/tests/integration" "${PROJECT_SOURCE_DIR}/control_svc")
target_compile_definitions(test_demo_flight_integration PRIVATE
  FLIGHTSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  FLIGHTSIM_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}"
  FLIGHTSIM_TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
add_dependencies(test_demo_flight_integration flightsim solver_fixture dynamics_svc control_svc)

# The FLU stop on the real solver (actuator disks, coarse mesh): long.
flightsim_add_gtest(test_rotor_stop_euler_long
  SOURCES test_rotor_stop_euler_long.cpp ${PROJECT_SOURCE_DIR}/tests/integration/run_helpers.cpp
  LIBS flightsim::bus flightsim::scenario flightsim::util flightsim_plot_lib
  LABELS integration long)
target_include_directories(test_rotor_stop_euler_long PRIVATE
  "${CMAKE_CURRENT_SOURCE_DIR}" "${PROJECT_SOURCE_DIR}/tests/integration" "${PROJECT_SOURCE_DIR}/control_svc")
target_compile_definitions(test_rotor_stop_euler_long PRIVATE
  FLIGHTSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  FLIGHTSIM_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}"
  FLIGHTSIM_TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
add_dependencies(test_rotor_stop_euler_long flightsim solver_ranks dynamics_svc control_svc)
