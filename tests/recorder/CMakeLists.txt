# SPDX-License-Identifier: MIT
# Tests of the MCAP library (common/mcap). The DDS parts get their own tests beside these.
flightsim_add_gtest(test_mcap_crc32 SOURCES test_crc32.cpp LIBS flightsim::mcap)
flightsim_add_gtest(test_mcap_roundtrip SOURCES test_mcap_roundtrip.cpp LIBS flightsim::mcap)
flightsim_add_gtest(test_mcap_damage SOURCES test_mcap_damage.cpp LIBS flightsim::mcap)
flightsim_add_gtest(test_mcap_mutation SOURCES test_mcap_mutation.cpp LIBS flightsim::mcap)
flightsim_add_gtest(test_mcap_info SOURCES test_mcap_info.cpp LIBS flightsim::mcap)

# Cross-check against an independent reader: Debian has no MCAP library or tool, so
# mcap_independent_check.py parses the files from the specification with struct + zlib.
add_executable(mcap_write_fixture mcap_write_fixture.cpp)
target_link_libraries(mcap_write_fixture PRIVATE flightsim::mcap flightsim::warnings)
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  add_test(NAME mcap_independent_check
           COMMAND Python3::Interpreter "${CMAKE_CURRENT_SOURCE_DIR}/mcap_independent_check.py"
                   $<TARGET_FILE:mcap_write_fixture> "${CMAKE_CURRENT_BINARY_DIR}/mcap_check")
  set_tests_properties(mcap_independent_check PROPERTIES LABELS unit SKIP_RETURN_CODE 77 TIMEOUT 60)
endif()

# libFuzzer target: -DFLIGHTSIM_MCAP_FUZZ=ON with clang. `bin/fuzz_mcap_reader -max_total_time=60`
if(FLIGHTSIM_MCAP_FUZZ)
  if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    add_executable(fuzz_mcap_reader fuzz_mcap_reader.cpp)
    target_compile_options(fuzz_mcap_reader PRIVATE -fsanitize=fuzzer,address,undefined)
    target_link_options(fuzz_mcap_reader PRIVATE -fsanitize=fuzzer,address,undefined)
    target_link_libraries(fuzz_mcap_reader PRIVATE flightsim::mcap flightsim::warnings)
  else()
    message(WARNING "FLIGHTSIM_MCAP_FUZZ needs clang; test_mcap_mutation covers the reader with gcc")
  endif()
endif()

# The recorder on the bus: real processes on loopback (label integration: run one at a time).
if(TARGET flightsim_recorder_node)
  flightsim_add_gtest(test_repeat_filter SOURCES test_repeat_filter.cpp LIBS flightsim::recorder_node)
  flightsim_add_gtest(test_recorder_bus SOURCES test_recorder_bus.cpp
    LIBS flightsim::recorder_node flightsim::mcap flightsim::bus LABELS integration)
  target_compile_definitions(test_recorder_bus PRIVATE FLIGHTSIM_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}"
                            FLIGHTSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_include_directories(test_recorder_bus PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
  add_dependencies(test_recorder_bus recorder)
endif()
if(Python3_Interpreter_FOUND)
  # The replay fixture (a launcher's recording.mcap) through the same independent reader.
  add_test(NAME mcap_independent_check_recording
           COMMAND Python3::Interpreter "${CMAKE_CURRENT_SOURCE_DIR}/mcap_independent_check.py"
                   --file "${PROJECT_SOURCE_DIR}/tests/replay/fixture/loop_50.mcap")
  set_tests_properties(mcap_independent_check_recording PROPERTIES LABELS unit SKIP_RETURN_CODE 77 TIMEOUT 60)
endif()

# The Foxglove bridge (issue 24): the protocol and scene as data, then the real processes with
# Foxglove's own client from npm (scripts/foxglove_client.sh installs it into a cache folder).
if(TARGET flightsim_foxglove)
  flightsim_add_gtest(test_foxglove_protocol SOURCES foxglove/test_foxglove_protocol.cpp LIBS flightsim::foxglove)
  add_test(NAME foxglove_bridge_with_foxglove_client
           COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/foxglove/bridge_with_foxglove_client.sh" "${CMAKE_RUNTIME_OUTPUT_DIRECTORY}"
                   "${PROJECT_SOURCE_DIR}" "${CMAKE_CURRENT_BINARY_DIR}/foxglove_bridge")
  set_tests_properties(foxglove_bridge_with_foxglove_client PROPERTIES LABELS integration RUN_SERIAL TRUE TIMEOUT 600)
endif()
