# SPDX-License-Identifier: MIT
add_library(flightsim_meshgen_test_support STATIC mesh_probe.cpp)
target_link_libraries(flightsim_meshgen_test_support PUBLIC flightsim::meshgen flightsim::solver
                      PRIVATE Gmsh::gmsh flightsim::warnings)

flightsim_add_gtest(test_meshgen_geometry
  SOURCES test_geometry.cpp
  LIBS flightsim::meshgen)

flightsim_add_gtest(test_meshgen_rotor_zone
  SOURCES test_rotor_zone.cpp
  LIBS flightsim_meshgen_test_support)

flightsim_add_gtest(test_meshgen_cache
  SOURCES test_cache.cpp
  LIBS flightsim_meshgen_test_support)

flightsim_add_gtest(test_meshgen_conformal
  SOURCES test_conformal.cpp
  LIBS flightsim_meshgen_test_support Gmsh::gmsh)

# The coarse octorotor as the demo meshes it (about 25 s).
flightsim_add_gtest(test_meshgen_body_surface
  SOURCES test_body_surface.cpp
  LIBS flightsim_meshgen_test_support)
target_compile_definitions(test_meshgen_body_surface PRIVATE FLIGHTSIM_CONFIGS_DIR="${PROJECT_SOURCE_DIR}/configs")

# Whole aircraft: minutes on a laptop core. The reduced octorotor (test_aircraft.cpp) is here
# too: at its sizes Gmsh 4.8's surface mesher (delaunayizeBDS) did not finish.
flightsim_add_gtest(test_meshgen_presets_long
  SOURCES test_aircraft.cpp test_presets_long.cpp
  LIBS flightsim_meshgen_test_support
  LABELS long)
target_compile_definitions(test_meshgen_presets_long PRIVATE FLIGHTSIM_CONFIGS_DIR="${PROJECT_SOURCE_DIR}/configs")
