# SPDX-License-Identifier: MIT
# Process supervisor tests: real child processes (/bin/sh scripts), each test well under 5 s.
flightsim_add_gtest(test_launcher_core
  SOURCES
    test_log_tail.cpp
    test_process_probe.cpp
    test_process_start.cpp
    test_process_stop.cpp
    test_parent_death.cpp
    test_program_lookup.cpp
    test_stop_signals.cpp
  LIBS flightsim::launcher_core)

# The meshing step (prepare_mesh): one real single-rotor mesh, a few seconds.
if(TARGET flightsim::meshgen)
  flightsim_add_gtest(test_launcher_mesh
    SOURCES test_prepare_mesh.cpp
    LIBS flightsim_launcher_mesh flightsim::meshgen)
  target_compile_definitions(test_launcher_mesh PRIVATE FLIGHTSIM_CONFIGS_DIR="${PROJECT_SOURCE_DIR}/configs")
endif()

# The live progress line (no processes).
flightsim_add_gtest(test_launcher_progress
  SOURCES test_progress_line.cpp
  LIBS flightsim_launcher_app)

# The hosts file and DDS profile of a run over several hosts (no processes).
flightsim_add_gtest(test_launcher_hosts_file
  SOURCES test_hosts_file.cpp
  LIBS flightsim_launcher_app)

# The run folder across attempts: earlier logs kept.
flightsim_add_gtest(test_launcher_run_folder
  SOURCES test_run_folder.cpp
  LIBS flightsim_launcher_app)

# `flightsim study`'s plan over the committed study files (no processes).
flightsim_add_gtest(test_launcher_study_plan
  SOURCES test_study_plan.cpp
  LIBS flightsim_launcher_app)
target_compile_definitions(test_launcher_study_plan PRIVATE FLIGHTSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
