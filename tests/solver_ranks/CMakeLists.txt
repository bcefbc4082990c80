# SPDX-License-Identifier: MIT
flightsim_add_gtest(test_solver_numerics
  SOURCES numerics/test_roe_flux.cpp numerics/test_boundary_states.cpp numerics/test_muscl.cpp
  LIBS flightsim::solver_numerics)

# Meshes generated through the Gmsh API at test time (never committed).
add_library(flightsim_solver_test_support STATIC support/test_meshes.cpp support/airfoil_section.cpp)
target_include_directories(flightsim_solver_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(flightsim_solver_test_support PUBLIC flightsim::solver Gmsh::gmsh PRIVATE flightsim::warnings)

# The 2-D NACA 0012 section by hand (issue 23): `airfoil_section --help`.
add_executable(airfoil_section assembly/airfoil_section_main.cpp)
target_link_libraries(airfoil_section PRIVATE flightsim_solver_test_support CLI11::CLI11 flightsim::warnings)

flightsim_add_gtest(test_solver_airfoil_section
  SOURCES assembly/test_airfoil_section.cpp
  LIBS flightsim::solver flightsim_solver_test_support
  LABELS verification)

flightsim_add_gtest(test_solver_munk_moment
  SOURCES assembly/test_munk_moment.cpp
  LIBS flightsim::solver flightsim_solver_test_support
  LABELS verification)

flightsim_add_gtest(test_solver_mesh
  SOURCES mesh/test_mesh_build.cpp mesh/test_wall_surface.cpp
  LIBS flightsim::solver flightsim_solver_test_support)

flightsim_add_gtest(test_solver_interface_overlap
  SOURCES interface/test_interface_overlap.cpp
  LIBS flightsim::solver flightsim_solver_test_support Gmsh::gmsh)

flightsim_add_gtest(test_solver_gcl
  SOURCES motion/test_gcl.cpp
  LIBS flightsim::solver flightsim_solver_test_support
  LABELS verification)

flightsim_add_gtest(test_solver_sod
  SOURCES time/test_sod.cpp
  LIBS flightsim::solver flightsim_solver_test_support
  LABELS verification)

flightsim_add_gtest(test_solver_assembly
  SOURCES assembly/test_green_gauss.cpp assembly/test_gradients_of_cells.cpp assembly/test_wall_forces.cpp
          time/test_breakdown.cpp
  LIBS flightsim::solver flightsim_solver_test_support)

flightsim_add_gtest(test_solver_vortex
  SOURCES time/test_vortex.cpp
  LIBS flightsim::solver flightsim_solver_test_support
  LABELS verification)

flightsim_add_gtest(test_solver_vortex_long
  SOURCES time/test_vortex_long.cpp
  LIBS flightsim::solver flightsim_solver_test_support
  LABELS verification long)

# Replaces the global operator new to count allocations, which the sanitizers' own allocator
# forbids: not built with FLIGHTSIM_SANITIZE.
if(NOT FLIGHTSIM_SANITIZE)
  flightsim_add_gtest(test_solver_no_allocation
    SOURCES time/test_no_allocation.cpp
    LIBS flightsim::solver flightsim_solver_test_support)
  target_compile_definitions(test_solver_no_allocation PRIVATE FLIGHTSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()

flightsim_add_gtest(test_solver_lusgs
  SOURCES time/test_lusgs.cpp
  LIBS flightsim::solver flightsim_solver_test_support
  LABELS verification)

flightsim_add_gtest(test_solver_galilean
  SOURCES time/test_galilean.cpp
  LIBS flightsim::solver flightsim_solver_test_support
  LABELS verification)

if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/meshgen/CMakeLists.txt")
  add_subdirectory(meshgen)
endif()

# One source list run serially and under MPI at 2 and 3 ranks (STYLE §3.7).
add_library(flightsim_solver_mpi_gtest_main STATIC support/mpi_gtest_main.cpp)
target_link_libraries(flightsim_solver_mpi_gtest_main PUBLIC GTest::gtest MPI::MPI_CXX PRIVATE flightsim::warnings)

# flightsim_solver_mpi_test(NAME SOURCES ... RANKS 1 2 3 [LABELS ...]): np=1 runs without mpiexec.
# Leak checking is off for these: Open MPI's dlopen'ed components keep allocations to exit
# (address and UB checks stay on; the serial tests check leaks in our code).
function(flightsim_solver_mpi_test name)
  cmake_parse_arguments(arg "" "" "SOURCES;RANKS;LABELS" ${ARGN})
  add_executable(${name} ${arg_SOURCES})
  target_link_libraries(${name} PRIVATE flightsim::solver flightsim_solver_test_support flightsim_solver_mpi_gtest_main
                        GTest::gtest MPI::MPI_CXX flightsim::warnings)
  set(labels unit)
  if(arg_LABELS)
    set(labels ${arg_LABELS})
  endif()
  foreach(np IN LISTS arg_RANKS)
    if(np EQUAL 1)
      add_test(NAME ${name}.np1 COMMAND ${name})
    else()
      add_test(NAME ${name}.np${np} COMMAND ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} ${np} --oversubscribe
               $<TARGET_FILE:${name}>)
    endif()
    set_tests_properties(${name}.np${np} PROPERTIES PROCESSORS ${np} LABELS "${labels}" TIMEOUT 120
      ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMPI_MCA_btl_vader_single_copy_mechanism=none;ASAN_OPTIONS=detect_leaks=0")
  endforeach()
endfunction()

flightsim_solver_mpi_test(test_solver_ranks
  SOURCES parallel/test_rank_equivalence.cpp
  RANKS 1 2 3 LABELS verification)

flightsim_solver_mpi_test(test_solver_run
  SOURCES run/test_flow_run.cpp
  RANKS 1 2)

flightsim_add_gtest(test_solver_bridge
  SOURCES bridge/test_solver_bus.cpp
  LIBS flightsim_solver_bridge)

# Rotor models (issue 5): blade elements, polars, actuator disks in computed flow.
add_library(flightsim_solver_rotor_cases STATIC support/stretched_box.cpp rotor/hover_case.cpp)
target_include_directories(flightsim_solver_rotor_cases PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(flightsim_solver_rotor_cases PRIVATE FLIGHTSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(flightsim_solver_rotor_cases PUBLIC flightsim::solver PRIVATE flightsim::warnings)

# The actuator disk's descent sweep by hand (issue 23): `descent_sweep --help`.
add_executable(descent_sweep rotor/descent_sweep_main.cpp)
target_link_libraries(descent_sweep PRIVATE flightsim_solver_rotor_cases CLI11::CLI11 flightsim::warnings)

flightsim_add_gtest(test_solver_rotor_hover
  SOURCES rotor/test_hover.cpp
  LIBS flightsim_solver_rotor_cases
  LABELS verification)
flightsim_add_gtest(test_solver_rotor_hover_long
  SOURCES rotor/test_hover_long.cpp
  LIBS flightsim_solver_rotor_cases
  LABELS verification long)

flightsim_add_gtest(test_solver_blade_element
  SOURCES rotor/test_blade_element.cpp
  LIBS flightsim::solver)
target_compile_definitions(test_solver_blade_element PRIVATE FLIGHTSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

flightsim_solver_mpi_test(test_solver_actuator_disk SOURCES rotor/test_actuator_disk.cpp RANKS 1 2 3)
target_compile_definitions(test_solver_actuator_disk PRIVATE FLIGHTSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

flightsim_add_gtest(test_solver_hover_bemt
  SOURCES rotor/test_hover_bemt.cpp
  LIBS flightsim::solver_numerics)

flightsim_add_gtest(test_solver_momentum_slipstream
  SOURCES rotor/test_momentum_slipstream.cpp rotor/test_induced_velocity_fit.cpp
  LIBS flightsim::solver_numerics)

# The vortex-ring state (0.25 and 0.75 v_h, about 3.6 min on one core); the whole sweep from 0
# to 3 v_h against Castles & Gray's measurement (about 17 min) is labelled long.
flightsim_add_gtest(test_solver_rotor_descent
  SOURCES rotor/test_vortex_ring.cpp
  LIBS flightsim_solver_rotor_cases
  LABELS verification)
flightsim_add_gtest(test_solver_rotor_descent_long
  SOURCES rotor/test_vortex_ring_long.cpp
  LIBS flightsim_solver_rotor_cases
  LABELS verification long)

# The viewer's lattice sampled from the flow (issue 8).
flightsim_solver_mpi_test(test_solver_lattice_sampler SOURCES sampling/test_lattice_sampler.cpp RANKS 1 2 3)
flightsim_add_gtest(test_solver_nearest_centre SOURCES sampling/test_nearest_centre.cpp
  LIBS flightsim::solver flightsim_solver_test_support)

# The solver's VTU series read back by VTK's readers (python3-vtk9, from scripts/setup.sh).
flightsim_solver_mpi_test(test_solver_vtk SOURCES io/test_vtu_opens_in_vtk.cpp RANKS 2 LABELS verification)
target_compile_definitions(test_solver_vtk PRIVATE FLIGHTSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Zones turning behind sliding interfaces in the flow solver (meshed by meshgen at test time).
if(TARGET flightsim::meshgen)
  add_library(flightsim_two_zone_mesh STATIC interface/two_zone_mesh.cpp)
  target_link_libraries(flightsim_two_zone_mesh PUBLIC flightsim::solver PRIVATE flightsim::meshgen flightsim::warnings)
  flightsim_add_gtest(test_solver_sliding_flow
    SOURCES interface/test_sliding_flow.cpp
    LIBS flightsim::solver flightsim_two_zone_mesh flightsim_solver_test_support
    LABELS verification)
  flightsim_solver_mpi_test(test_solver_sliding_ranks SOURCES interface/test_sliding_ranks.cpp RANKS 1 2 3
                            LABELS verification)
  target_link_libraries(test_solver_sliding_ranks PRIVATE flightsim_two_zone_mesh)
  flightsim_add_gtest(test_solver_sliding_acoustics
    SOURCES interface/test_acoustic_pulse.cpp
    LIBS flightsim::solver flightsim_two_zone_mesh flightsim_solver_test_support
    LABELS verification)
  flightsim_add_gtest(test_solver_spinning_rotors
    SOURCES motion/test_spinning_rotors.cpp
    LIBS flightsim::solver flightsim_two_zone_mesh flightsim_solver_test_support)
  target_include_directories(test_solver_spinning_rotors PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/interface)
  flightsim_solver_mpi_test(test_solver_lattice_turning_zone SOURCES sampling/test_lattice_turning_zone.cpp RANKS 1 2)
  target_link_libraries(test_solver_lattice_turning_zone PRIVATE flightsim_two_zone_mesh)
  target_include_directories(test_solver_lattice_turning_zone PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  if(TARGET test_solver_no_allocation)
    target_link_libraries(test_solver_no_allocation PRIVATE flightsim_two_zone_mesh)
    target_include_directories(test_solver_no_allocation PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
    target_compile_definitions(test_solver_no_allocation PRIVATE FLIGHTSIM_HAVE_TWO_ZONE_MESH)
  endif()
  flightsim_add_gtest(test_solver_tilting_zone
    SOURCES interface/test_tilting_zone.cpp
    LIBS flightsim::solver flightsim::meshgen flightsim_solver_test_support
    LABELS verification)
  add_library(flightsim_pitch_rotor_mesh STATIC interface/pitch_rotor_mesh.cpp)
  target_link_libraries(flightsim_pitch_rotor_mesh PUBLIC flightsim::solver PRIVATE flightsim::meshgen flightsim::warnings)
  flightsim_add_gtest(test_solver_blade_pitch
    SOURCES interface/test_blade_pitch.cpp
    LIBS flightsim::solver flightsim::meshgen flightsim_pitch_rotor_mesh flightsim_solver_test_support
    LABELS verification)
  target_compile_definitions(test_solver_blade_pitch PRIVATE FLIGHTSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  flightsim_solver_mpi_test(test_solver_blade_pitch_ranks SOURCES interface/test_blade_pitch_ranks.cpp RANKS 1 2 3
                            LABELS verification)
  target_link_libraries(test_solver_blade_pitch_ranks PRIVATE flightsim_pitch_rotor_mesh)
  flightsim_add_gtest(test_solver_resolved_loads
    SOURCES rotor/test_resolved_loads.cpp
    LIBS flightsim::solver flightsim::meshgen flightsim_solver_test_support)
endif()

# The flight driver and its seams (issue 20), the parts' loads: no DDS.
flightsim_add_gtest(test_solver_flight_driver
  SOURCES flight/test_flight_driver.cpp
  LIBS flightsim::solver_flight flightsim_solver_test_support)

# The layering check (cmake/check_layers.cmake) refuses an include up a layer, naming it; the
# real tree passes it on every build.
add_test(NAME solver_layers_refuse_an_upward_include
  COMMAND ${CMAKE_COMMAND} -DSRC=${CMAKE_CURRENT_SOURCE_DIR}/layers/upward -P ${PROJECT_SOURCE_DIR}/cmake/check_layers.cmake)
set_tests_properties(solver_layers_refuse_an_upward_include PROPERTIES LABELS unit WILL_FAIL FALSE
  PASS_REGULAR_EXPRESSION "mesh/cell_shapes.hpp: #include \"time/flow_solver.hpp\": mesh \\(layer 1\\) may not include time \\(layer 4\\)")
add_test(NAME solver_layers_hold_in_the_tree
  COMMAND ${CMAKE_COMMAND} -DSRC=${PROJECT_SOURCE_DIR}/solver_ranks/src -P ${PROJECT_SOURCE_DIR}/cmake/check_layers.cmake)
set_tests_properties(solver_layers_hold_in_the_tree PROPERTIES LABELS unit)

# A flight resumed from its checkpoint goes on bit for bit (issue 22), 1 and 2 ranks.
if(TARGET flightsim::meshgen)
  flightsim_solver_mpi_test(test_solver_flight_resume SOURCES flight/test_flight_resume.cpp RANKS 1 2)
  target_link_libraries(test_solver_flight_resume PRIVATE flightsim::solver_flight flightsim::meshgen)
  target_compile_definitions(test_solver_flight_resume PRIVATE FLIGHTSIM_TEST_DIR="${PROJECT_SOURCE_DIR}/tests/integration")
endif()
