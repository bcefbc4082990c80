# SPDX-License-Identifier: MIT
# Tests mirror the source tree. Labels: unit, verification, integration, replay; `long`
# marks runs kept out of CI (ctest -LE long).
include(GoogleTest)

# flightsim_add_gtest(NAME SOURCES a.cpp b.cpp LIBS lib1 lib2 [LABELS l1 l2])
function(flightsim_add_gtest name)
  cmake_parse_arguments(arg "" "" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${arg_SOURCES})
  target_link_libraries(${name} PRIVATE ${arg_LIBS} GTest::gtest GTest::gtest_main flightsim::warnings)
  set(labels unit)
  if(arg_LABELS)
    set(labels ${arg_LABELS})
  endif()
  # Multi-process tests start many processes on 2 cores: run them one at a time.
  set(serial FALSE)
  if("integration" IN_LIST labels OR "replay" IN_LIST labels)
    set(serial TRUE)
  endif()
  gtest_discover_tests(${name} PROPERTIES RUN_SERIAL ${serial} DISCOVERY_TIMEOUT 30 TEST_LIST ${name}_TESTS)
  # Labels are set after discovery from the discovered list: passed through PROPERTIES, a
  # list of labels reaches ctest as separate arguments and only the first one sticks.
  set(label_script "${CMAKE_CURRENT_BINARY_DIR}/${name}_labels.cmake")
  file(WRITE "${label_script}"
    "foreach(test IN LISTS ${name}_TESTS)\n  set_tests_properties(\"\${test}\" PROPERTIES LABELS \"${labels}\")\nendforeach()\n")
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES "${label_script}")
endfunction()

foreach(dir common solver_ranks dynamics_svc control_svc viewer_svc recorder launcher integration replay studies scripts)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt" AND NOT dir IN_LIST FLIGHTSIM_SKIP)
    add_subdirectory(${dir})
  endif()
endforeach()
