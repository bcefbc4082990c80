# SPDX-License-Identifier: MIT
# Parametric rotor zones and aircraft bodies meshed with the Gmsh C++ API (OpenCASCADE kernel),
# cached by a hash of the parameters (issue 4, part 1). No DDS, no MPI.
add_library(flightsim_meshgen STATIC
  src/meshgen/aircraft_file.cpp
  src/meshgen/airframe_parts.cpp
  src/meshgen/conformal_model.cpp
  src/meshgen/generate.cpp
  src/meshgen/gmsh_scope.cpp
  src/meshgen/inspect_mesh.cpp
  src/meshgen/mesh_cache.cpp
  src/meshgen/mesh_request.cpp
  src/meshgen/model_tools.cpp
  src/meshgen/naca4.cpp
  src/meshgen/occ_body.cpp
  src/meshgen/occ_rotor.cpp
  src/meshgen/rotor_geometry.cpp)
add_library(flightsim::meshgen ALIAS flightsim_meshgen)
target_include_directories(flightsim_meshgen PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_compile_features(flightsim_meshgen PUBLIC cxx_std_20)
target_link_libraries(flightsim_meshgen PUBLIC flightsim::scenario flightsim::mesh_naming PRIVATE Gmsh::gmsh flightsim::warnings)

# flightsim_mesh AIRCRAFT.yaml --preset coarse --out FILE.msh [--blades|--no-blades]
add_executable(flightsim_mesh app/flightsim_mesh_main.cpp)
target_link_libraries(flightsim_mesh PRIVATE flightsim::meshgen CLI11::CLI11 flightsim::warnings)

# mesh_bench: one JSON line, cells and seconds per aircraft and preset (DESIGN §6, bench mesh).
add_executable(mesh_bench app/mesh_bench_main.cpp)
target_link_libraries(mesh_bench PRIVATE flightsim::meshgen CLI11::CLI11 flightsim::warnings)
target_compile_definitions(mesh_bench PRIVATE FLIGHTSIM_CONFIGS_DIR="${PROJECT_SOURCE_DIR}/configs")
