# SPDX-License-Identifier: MIT
# Shared libraries: the one Vec3, the solver's parameter structs, scenario schema and loader, logging, CLI, signals, the bus library, the
# body frames (Euler angles), the MCAP library, the mesh naming contract and the mesh generator.
foreach(dir geometry util solver_params scenario bus service frames mcap mesh_naming meshgen)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt")
    add_subdirectory(${dir})
  endif()
endforeach()
