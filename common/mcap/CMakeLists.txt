# SPDX-License-Identifier: MIT
# flightsim::mcap — the project's own MCAP writer, reader, recovery and info (https://mcap.dev/spec).
add_library(flightsim_mcap
  mcap/byte_source.cpp
  mcap/chunk_decoder.cpp
  mcap/crc32.cpp
  mcap/mcap_info.cpp
  mcap/mcap_reader.cpp
  mcap/mcap_recover.cpp
  mcap/mcap_writer.cpp
  mcap/record_parse.cpp
  mcap/record_serialize.cpp
  mcap/zstd_codec.cpp)
add_library(flightsim::mcap ALIAS flightsim_mcap)
target_include_directories(flightsim_mcap PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(flightsim_mcap PUBLIC Threads::Threads PRIVATE PkgConfig::ZSTD flightsim::warnings)

# Fuzzing build (clang): instrument the library for coverage and ASan/UBSan; the target
# fuzz_mcap_reader itself is in tests/recorder.
option(FLIGHTSIM_MCAP_FUZZ "Build the libFuzzer target fuzz_mcap_reader (clang only)" OFF)
if(FLIGHTSIM_MCAP_FUZZ AND CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  target_compile_options(flightsim_mcap PRIVATE -fsanitize=fuzzer-no-link,address,undefined)
endif()
