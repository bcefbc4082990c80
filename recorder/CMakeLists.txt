# SPDX-License-Identifier: MIT
# recorder: DDS adapter (node/), the Foxglove WebSocket bridge (foxglove/) and the `recorder`
# command (app/); the MCAP library is common/mcap.
foreach(dir node foxglove app)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt")
    add_subdirectory(${dir})
  endif()
endforeach()
