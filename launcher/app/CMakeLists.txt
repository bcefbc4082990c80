# SPDX-License-Identifier: MIT
# The meshing step (scenario -> cached mesh), a library of its own so that it is tested without DDS.
add_library(flightsim_launcher_mesh STATIC prepare_mesh.cpp)
target_include_directories(flightsim_launcher_mesh PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(flightsim_launcher_mesh PUBLIC flightsim::scenario PRIVATE flightsim::warnings)
if(TARGET flightsim::meshgen)
  target_link_libraries(flightsim_launcher_mesh PRIVATE flightsim::meshgen)
  target_compile_definitions(flightsim_launcher_mesh PRIVATE FLIGHTSIM_HAVE_MESHGEN)
endif()

add_library(flightsim_launcher_app STATIC run_command.cpp run_checkpoints.cpp run_folder.cpp run_supervisor.cpp progress.cpp bench_command.cpp
            hosts_file.cpp preflight.cpp run_staging.cpp shell_command.cpp
            study_command.cpp study_plan.cpp)
target_include_directories(flightsim_launcher_app PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(flightsim_launcher_app PUBLIC flightsim::launcher_core flightsim::bus flightsim::scenario
                      flightsim::util flightsim_launcher_mesh PRIVATE flightsim::mcap yaml-cpp flightsim::warnings)
target_compile_definitions(flightsim_launcher_app PRIVATE
  FLIGHTSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}" MPIEXEC_EXECUTABLE="${MPIEXEC_EXECUTABLE}")

add_executable(flightsim main.cpp)
target_link_libraries(flightsim PRIVATE flightsim_launcher_app flightsim::warnings)

# Building `flightsim` builds every process it starts. Some are defined in folders configured
# after this one (viewer_svc, recorder), so the dependencies are added at the end of the top level.
function(flightsim_launcher_depends_on_processes)
  foreach(process dynamics_svc control_svc solver_fixture solver_ranks viewer_svc recorder)
    if(TARGET ${process})
      add_dependencies(flightsim ${process})
    endif()
  endforeach()
endfunction()
cmake_language(DEFER DIRECTORY "${PROJECT_SOURCE_DIR}" CALL flightsim_launcher_depends_on_processes)
