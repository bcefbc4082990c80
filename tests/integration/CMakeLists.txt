# SPDX-License-Identifier: MIT
# Multi-process tests through the real launcher, MPI ranks and DDS on loopback.
foreach(suite loop faults restarts)
  flightsim_add_gtest(test_${suite}_integration
    SOURCES test_${suite}.cpp run_helpers.cpp
    LIBS flightsim::bus flightsim::scenario flightsim::util
    LABELS integration)
  target_compile_definitions(test_${suite}_integration PRIVATE
    FLIGHTSIM_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}"
    FLIGHTSIM_TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
  # The processes under test must be built first.
  add_dependencies(test_${suite}_integration flightsim solver_fixture dynamics_svc control_svc recorder)
endforeach()

# `flightsim study` and the launcher's checks before anything starts; every study file's
# first steps on the real solver (meshes the two aircraft's coarse presets once: minutes).
flightsim_add_gtest(test_study_integration
  SOURCES test_study.cpp run_helpers.cpp
  LIBS flightsim::util
  LABELS integration)
target_compile_definitions(test_study_integration PRIVATE
  FLIGHTSIM_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}"
  FLIGHTSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(test_study_integration flightsim solver_ranks dynamics_svc control_svc)

# Benchmarks are not timed tests; these only check that each built one runs and prints
# the keys DESIGN §6 asks of it (last stdout line, JSON).
add_test(NAME bench_loop_smoke COMMAND flightsim bench loop --quick)
set_tests_properties(bench_loop_smoke PROPERTIES LABELS integration RUN_SERIAL TRUE
  PASS_REGULAR_EXPRESSION "\"steps\": 2000")
# The inner solvers' flight comparison (scripts/bench_inner.sh): 1 s of the demo three times
# (the reference, the demo file's setting, three multigrid levels), compared.
add_test(NAME bench_inner_smoke COMMAND flightsim bench inner --quick)
set_tests_properties(bench_inner_smoke PROPERTIES LABELS integration RUN_SERIAL TRUE PROCESSORS 2 TIMEOUT 900
  ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;FLIGHTSIM_MESH_CACHE=${CMAKE_BINARY_DIR}/mesh-cache-demo"
  PASS_REGULAR_EXPRESSION "\"demo_file\": {\"wall_s\".*\"lusgs_1_multigrid_3\": {\"wall_s\"")
if(TARGET bench_viewer)
  add_test(NAME bench_viewer_smoke COMMAND flightsim bench viewer --quick)
  set_tests_properties(bench_viewer_smoke PROPERTIES LABELS integration
    PASS_REGULAR_EXPRESSION "\"width\": [0-9]+.*\"height\": [0-9]+.*\"lattice_points\": [0-9]+.*\"ms_per_frame\": [0-9.]+")
endif()
if(TARGET interface_bench)
  add_test(NAME bench_interface_smoke COMMAND flightsim bench interface --quick)
  set_tests_properties(bench_interface_smoke PROPERTIES LABELS integration RUN_SERIAL TRUE
    ENVIRONMENT "FLIGHTSIM_MESH_CACHE=${CMAKE_BINARY_DIR}/mesh-cache-bench"
    PASS_REGULAR_EXPRESSION "\"interface_share\": [0-9.]+.*\"conservative_interface_share\": [0-9.]+")
endif()
if(TARGET recorder)
  add_test(NAME bench_recorder_smoke COMMAND flightsim bench recorder --quick)
  set_tests_properties(bench_recorder_smoke PROPERTIES LABELS integration RUN_SERIAL TRUE
    PASS_REGULAR_EXPRESSION "\"mb_per_s\": [0-9.]+.*\"messages_published\": [0-9]+.*\"messages_recorded\": [0-9]+")
  # The Foxglove bridge's (issue 24): the fixture loop, Foxglove's client from npm.
  add_test(NAME bench_foxglove_smoke COMMAND flightsim bench foxglove --quick)
  set_tests_properties(bench_foxglove_smoke PROPERTIES LABELS integration RUN_SERIAL TRUE TIMEOUT 300
    PASS_REGULAR_EXPRESSION "\"total_mb_per_s\": [0-9.]+.*\"flight_slowdown_with_a_client\": [-0-9.]+")
endif()

# A run over several hosts: network namespaces stand in for them (issue 21; needs root, else skipped).
flightsim_add_gtest(test_multi_host_integration
  SOURCES test_multi_host.cpp run_helpers.cpp
  LIBS flightsim::bus flightsim::util LABELS integration)
target_compile_definitions(test_multi_host_integration PRIVATE
  FLIGHTSIM_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}"
  FLIGHTSIM_TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
add_dependencies(test_multi_host_integration flightsim solver_fixture dynamics_svc control_svc recorder)

# DDS Security on a run: a test PKI, readers with and without a permitted certificate (issue 21).
flightsim_add_gtest(test_security_integration
  SOURCES test_security.cpp run_helpers.cpp
  LIBS flightsim::bus LABELS integration)
target_compile_definitions(test_security_integration PRIVATE
  FLIGHTSIM_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}"
  FLIGHTSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(test_security_integration flightsim solver_fixture dynamics_svc control_svc recorder)

# A flight with resolved rotors behind a sliding interface (issue 4), on the real solver.
if(TARGET flightsim_meshgen)
  flightsim_add_gtest(test_resolved_flight_integration
    SOURCES test_resolved_flight.cpp run_helpers.cpp
    LIBS flightsim::bus flightsim::scenario flightsim::util flightsim::meshgen flightsim_plot_lib
    LABELS integration)
  target_include_directories(test_resolved_flight_integration PRIVATE "${PROJECT_SOURCE_DIR}/control_svc")
  target_compile_definitions(test_resolved_flight_integration PRIVATE
    FLIGHTSIM_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}"
    FLIGHTSIM_TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
  add_dependencies(test_resolved_flight_integration flightsim solver_ranks dynamics_svc control_svc)
endif()

# Issue 4's hover check through the real tool: one resolved SD-03 rotor (FLU) alone, 2 ranks,
# from the momentum-theory slipstream at 60 steps a revolution: the thrust over the last
# revolution within 15 % of blade-element momentum theory. Coarse preset (about 149 k cells;
# Gmsh's meshings of it differ by a few hundred cells from run to run): 8 inner iterations a
# step, 12 revolutions, settled from the 9th (about 5 minutes). The medium preset, as measured
# with 4 inner iterations over 20 revolutions, is labelled long (about 8 minutes).
if(TARGET flightsim_spin)
  set(hover_args_coarse --inner 8 --revolutions 12)
  set(hover_args_medium --inner 4 --revolutions 20)
  foreach(preset coarse medium)
    add_test(NAME resolved_hover_${preset}_within_bemt
      COMMAND ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} 2 --oversubscribe $<TARGET_FILE:flightsim_spin>
              ${PROJECT_SOURCE_DIR}/configs/aircraft/sd03_octorotor.yaml --rotor FLU --preset ${preset}
              --out ${CMAKE_CURRENT_BINARY_DIR}/resolved_hover_${preset} ${hover_args_${preset}} --steps-per-rev 60
              --output-every 1200 --start slipstream --within-bemt 0.15)
    set_tests_properties(resolved_hover_${preset}_within_bemt PROPERTIES PROCESSORS 2 TIMEOUT 1500
      ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMPI_MCA_btl_vader_single_copy_mechanism=none;FLIGHTSIM_MESH_CACHE=${CMAKE_BINARY_DIR}/mesh-cache-hover")
  endforeach()
  # Blades that pitch: the hover thrust's rise from 7 to 11 deg collective within 15 % of
  # BEMT's (coarse preset with pitch zones, 8 revolutions each; about 6 minutes): long.
  add_test(NAME resolved_hover_collective_slope
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/hover_collective_slope.sh $<TARGET_FILE:flightsim_spin>
            ${PROJECT_SOURCE_DIR}/configs/aircraft/sd03_octorotor.yaml ${CMAKE_CURRENT_BINARY_DIR}/hover_collective_slope)
  set_tests_properties(resolved_hover_collective_slope PROPERTIES PROCESSORS 2 TIMEOUT 1800 LABELS "integration;long"
    ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMPI_MCA_btl_vader_single_copy_mechanism=none;FLIGHTSIM_MESH_CACHE=${CMAKE_BINARY_DIR}/mesh-cache-hover")
  add_test(NAME resolved_captive_collective_trim
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/captive_collective_trim.sh $<TARGET_FILE:flightsim_spin>
            ${PROJECT_SOURCE_DIR}/configs/aircraft/sd03_octorotor.yaml ${CMAKE_CURRENT_BINARY_DIR}/captive_collective_trim)
  add_test(NAME resolved_cyclic_moves_the_thrust_line
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/resolved_cyclic_moment.sh $<TARGET_FILE:flightsim_spin>
            ${PROJECT_SOURCE_DIR}/configs/aircraft/sd03_octorotor.yaml ${CMAKE_CURRENT_BINARY_DIR}/resolved_cyclic_moment)
  set_tests_properties(resolved_cyclic_moves_the_thrust_line PROPERTIES PROCESSORS 2 TIMEOUT 600 LABELS integration
    ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMPI_MCA_btl_vader_single_copy_mechanism=none;FLIGHTSIM_MESH_CACHE=${CMAKE_BINARY_DIR}/mesh-cache-trim")
  # The 000 descent with resolved blades, 100 steps (about 2 minutes after meshing the V-22-like
  # aircraft with its blades, 2 minutes more when not cached): long.
  add_test(NAME resolved_descent_000_starts_and_holds_its_rate
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/resolved_descent_start.sh $<TARGET_FILE:flightsim>
            ${PROJECT_SOURCE_DIR}/configs/studies/000_descent_004.yaml ${CMAKE_CURRENT_BINARY_DIR}/resolved_descent_start)
  set_tests_properties(resolved_descent_000_starts_and_holds_its_rate PROPERTIES PROCESSORS 2 TIMEOUT 1800
    LABELS "integration;long" ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")
  set_tests_properties(resolved_captive_collective_trim PROPERTIES PROCESSORS 2 TIMEOUT 600 LABELS integration
    ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMPI_MCA_btl_vader_single_copy_mechanism=none;FLIGHTSIM_MESH_CACHE=${CMAKE_BINARY_DIR}/mesh-cache-trim")
  # Caradonna & Tung's model rotor against the experiment (issue 23): C_T within 10 % of the
  # measured on the coarse preset (136 k cells, about 3 minutes of two cores), within 5 % on the
  # medium one (210 k cells, about 4 minutes: long); the five stations' section loads within
  # 12 % on the coarse preset (measured 0.8-8.3 % off; Gmsh's meshings differ run to run) and
  # the issue's 10 % on the medium one.
  set(caradonna_tol_coarse 0.10 0.12)
  set(caradonna_tol_medium 0.05 0.10)
  foreach(preset coarse medium)
    add_test(NAME caradonna_tung_hover_${preset}
      COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/caradonna_tung_hover.sh $<TARGET_FILE:flightsim_spin>
              ${PROJECT_SOURCE_DIR}/configs/aircraft/caradonna_tung.yaml
              ${CMAKE_CURRENT_SOURCE_DIR}/data/caradonna_tung_1981.json
              ${CMAKE_CURRENT_BINARY_DIR}/caradonna_tung_${preset} ${preset} ${caradonna_tol_${preset}})
    set_tests_properties(caradonna_tung_hover_${preset} PROPERTIES PROCESSORS 2 TIMEOUT 1200 LABELS integration
      ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMPI_MCA_btl_vader_single_copy_mechanism=none;FLIGHTSIM_MESH_CACHE=${CMAKE_BINARY_DIR}/mesh-cache-caradonna")
  endforeach()
  set_tests_properties(caradonna_tung_hover_medium PROPERTIES LABELS "integration;long")
  # Both presets are long (coarse: about 11 min of two cores); CI flies resolved blades in the
  # captive trim above and in ResolvedFlight.
  set_tests_properties(resolved_hover_coarse_within_bemt PROPERTIES LABELS "integration;long")
  set_tests_properties(resolved_hover_medium_within_bemt PROPERTIES LABELS "integration;long")
endif()
