# SPDX-License-Identifier: MIT
# Flow solver core. Kernels (src/numerics) are header-only; the library adds mesh input,
# grid motion, residual assembly and dual time stepping.
add_library(flightsim_solver_numerics INTERFACE)
add_library(flightsim::solver_numerics ALIAS flightsim_solver_numerics)
target_include_directories(flightsim_solver_numerics INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_compile_features(flightsim_solver_numerics INTERFACE cxx_std_20)
target_link_libraries(flightsim_solver_numerics INTERFACE flightsim::geometry)

# The layering of src/ (cmake/check_layers.cmake), checked before the solver builds: an include
# running back up a layer fails the build.
file(GLOB_RECURSE flightsim_solver_layer_sources CONFIGURE_DEPENDS src/*.hpp src/*.cpp)
add_custom_command(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/layers.stamp
  COMMAND ${CMAKE_COMMAND} -DSRC=${CMAKE_CURRENT_SOURCE_DIR}/src -DSTAMP=${CMAKE_CURRENT_BINARY_DIR}/layers.stamp
          -P ${PROJECT_SOURCE_DIR}/cmake/check_layers.cmake
  DEPENDS ${flightsim_solver_layer_sources} ${PROJECT_SOURCE_DIR}/cmake/check_layers.cmake
  COMMENT "Checking the solver's layering (cmake/check_layers.cmake)" VERBATIM)
add_custom_target(flightsim_solver_layers ALL DEPENDS ${CMAKE_CURRENT_BINARY_DIR}/layers.stamp)

add_library(flightsim_solver STATIC
  src/mesh/gmsh_reader.cpp
  src/mesh/mesh_builder.cpp
  src/mesh/rcm.cpp
  src/mesh/wall_surface.cpp
  src/mesh/partition.cpp
  src/parallel/mpi_exchange.cpp
  src/parallel/distribute.cpp
  src/io/vtu_writer.cpp
  src/io/checkpoint.cpp
  src/run/flow_run.cpp
  src/motion/grid_geometry.cpp
  src/assembly/gradient_limiter.cpp
  src/assembly/least_squares.cpp
  src/assembly/node_stencil.cpp
  src/assembly/residual.cpp
  src/assembly/wall_forces.cpp
  src/assembly/sliding_interface.cpp
  src/time/flow_solver.cpp
  src/time/agglomeration.cpp
  src/time/lusgs.cpp
  src/time/multigrid.cpp
  src/rotor/polar_file.cpp
  src/rotor/actuator_disk.cpp
  src/rotor/actuator_disk_set.cpp
  src/rotor/resolved_rotor_loads.cpp
  src/rotor/blade_strips.cpp
  src/sampling/lattice_sampler.cpp
  src/sampling/nearest_centre.cpp
  src/interface/face_bins.cpp
  src/interface/interface_side.cpp
  src/interface/interface_overlap.cpp)
add_library(flightsim::solver ALIAS flightsim_solver)
add_dependencies(flightsim_solver flightsim_solver_layers)
target_include_directories(flightsim_solver PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(flightsim_solver PUBLIC flightsim::solver_numerics flightsim::solver_params flightsim::mesh_naming flightsim::util MPI::MPI_CXX PRIVATE Gmsh::gmsh METIS::metis flightsim::warnings)

# The kernels for the CPU that builds them (FLIGHTSIM_SOLVER_ARCH, default native: +8 % cell
# updates per second on the sphere mesh here, AVX-512 and FMA against the x86-64 baseline). Hosts
# of one run share one binary, so build it for the oldest of them (e.g. x86-64-v3), or
# "baseline" for a binary that runs on any x86-64.
set(FLIGHTSIM_SOLVER_ARCH "native" CACHE STRING "-march for the solver kernels, or baseline")
if(NOT FLIGHTSIM_SOLVER_ARCH STREQUAL "baseline")
  target_compile_options(flightsim_solver PRIVATE -march=${FLIGHTSIM_SOLVER_ARCH})
endif()

# Parametric aircraft and rotor geometry meshed with Gmsh (issue 4) is common/meshgen.

# The flight: the step protocol written once (src/flight/flight_driver) over a port and a model;
# the Euler solver's model with its rotor models. No DDS here.
add_library(flightsim_solver_flight STATIC
  src/flight/airframe_loads_csv.cpp
  src/flight/flight_driver.cpp
  src/flight/flow_flight.cpp
  src/flight/flow_flight_setup.cpp
  src/flight/part_loads.cpp
  src/flight/rotor_commands.cpp
  src/flight/rotor_loads_csv.cpp
  src/flight/rotor_model_registry.cpp
  src/flight/rotor_models/actuator_disks.cpp
  src/flight/rotor_models/resolved_rotors.cpp)
add_library(flightsim::solver_flight ALIAS flightsim_solver_flight)
# The project's airfoil tables, the last place a polar is looked for.
target_compile_definitions(flightsim_solver_flight PRIVATE FLIGHTSIM_AIRFOIL_DIR="${PROJECT_SOURCE_DIR}/configs/airfoils")
target_link_libraries(flightsim_solver_flight PUBLIC flightsim::solver flightsim::scenario spdlog::spdlog PRIVATE flightsim::util flightsim::warnings)

# The rank's DDS adapter (conversions between samples and the flight's types) and the
# solver_ranks process (launched through mpirun by flightsim).
add_library(flightsim_solver_bridge STATIC src/bridge/solver_bus.cpp src/bridge/run_on_bus.cpp)
target_link_libraries(flightsim_solver_bridge PUBLIC flightsim::solver_flight flightsim::bus flightsim::scenario flightsim::util
                      flightsim::service Eigen3::Eigen PRIVATE flightsim::warnings)
add_executable(solver_ranks app/main.cpp)
target_link_libraries(solver_ranks PRIVATE flightsim_solver_bridge flightsim::scenario flightsim::util flightsim::service MPI::MPI_CXX
                      flightsim::warnings)

# The known loads the solver fixture publishes (tests check flights against them), and the
# fixture: the flow solver's stand-in on the bus, real MPI ranks (`solver.model: fixture`).
add_library(flightsim_fixture_load STATIC src/fixture/fixture_load.cpp)
target_include_directories(flightsim_fixture_load PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(flightsim_fixture_load PUBLIC flightsim::scenario Eigen3::Eigen PRIVATE flightsim::warnings)
add_executable(solver_fixture app/solver_fixture_main.cpp src/fixture/known_loads_flight.cpp)
target_link_libraries(solver_fixture PRIVATE flightsim_solver_bridge flightsim_fixture_load flightsim::service MPI::MPI_CXX
                      Eigen3::Eigen flightsim::warnings)

# flightsim_spin: resolved rotors turning in still air on MPI ranks, no bus (issue 4).
if(TARGET flightsim::meshgen)
  add_executable(flightsim_spin app/rotor_spin_main.cpp)
  target_link_libraries(flightsim_spin PRIVATE flightsim::solver_flight flightsim::meshgen CLI11::CLI11 MPI::MPI_CXX flightsim::warnings)
  target_compile_definitions(flightsim_spin PRIVATE FLIGHTSIM_AIRFOIL_DIR="${PROJECT_SOURCE_DIR}/configs/airfoils")
endif()

# `flightsim bench interface` (DESIGN §6): meshes through meshgen's cache; one JSON line last.
if(TARGET flightsim::meshgen)
  add_executable(interface_bench bench/interface_bench_main.cpp)
  target_compile_definitions(interface_bench PRIVATE FLIGHTSIM_CONFIGS_DIR="${PROJECT_SOURCE_DIR}/configs")
  target_link_libraries(interface_bench PRIVATE flightsim::solver flightsim::meshgen CLI11::CLI11 flightsim::warnings)
endif()

# `flightsim bench solver` (DESIGN §6): prints one JSON line last on stdout.
add_executable(solver_bench bench/solver_bench_main.cpp bench/kuhn_box.cpp)
target_include_directories(solver_bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/bench)
target_compile_definitions(solver_bench PRIVATE MPIEXEC_EXECUTABLE_PATH="${MPIEXEC_EXECUTABLE}")
target_link_libraries(solver_bench PRIVATE flightsim::solver CLI11::CLI11 MPI::MPI_CXX flightsim::warnings)
