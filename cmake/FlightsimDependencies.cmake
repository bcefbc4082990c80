# SPDX-License-Identifier: MIT
# All third-party dependencies, from Debian 12 packages (scripts/setup.sh installs them).
find_package(fastcdr REQUIRED)
find_package(fastrtps 2.9 REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(MPI REQUIRED COMPONENTS C CXX)
find_package(yaml-cpp REQUIRED)
find_package(spdlog REQUIRED)
find_package(CLI11 REQUIRED)
find_package(GTest REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(Boost 1.74 REQUIRED)  # headers only: Beast and Asio (the Foxglove bridge's WebSocket)
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(ZSTD REQUIRED IMPORTED_TARGET libzstd)
pkg_check_modules(EGL REQUIRED IMPORTED_TARGET egl)
pkg_check_modules(GLESV2 REQUIRED IMPORTED_TARGET glesv2)

find_program(FASTDDSGEN_EXECUTABLE fastddsgen REQUIRED)

# Gmsh and METIS ship no CMake config in Debian.
find_path(GMSH_INCLUDE_DIR gmsh.h REQUIRED)
find_library(GMSH_LIBRARY gmsh REQUIRED)
add_library(flightsim_gmsh INTERFACE)
target_include_directories(flightsim_gmsh SYSTEM INTERFACE ${GMSH_INCLUDE_DIR})
target_link_libraries(flightsim_gmsh INTERFACE ${GMSH_LIBRARY})
add_library(Gmsh::gmsh ALIAS flightsim_gmsh)

find_path(METIS_INCLUDE_DIR metis.h REQUIRED)
find_library(METIS_LIBRARY metis REQUIRED)
add_library(flightsim_metis INTERFACE)
target_include_directories(flightsim_metis SYSTEM INTERFACE ${METIS_INCLUDE_DIR})
target_link_libraries(flightsim_metis INTERFACE ${METIS_LIBRARY})
add_library(METIS::metis ALIAS flightsim_metis)

# OpenCV: only the modules the viewer needs, without Debian's libopencv-dev umbrella
# (which pulls VTK and the contrib modules).
find_path(OPENCV_INCLUDE_DIR opencv2/core.hpp PATH_SUFFIXES opencv4 REQUIRED)
add_library(flightsim_opencv INTERFACE)
target_include_directories(flightsim_opencv SYSTEM INTERFACE ${OPENCV_INCLUDE_DIR})
foreach(mod core imgproc imgcodecs videoio)
  find_library(OPENCV_${mod}_LIBRARY opencv_${mod} REQUIRED)
  target_link_libraries(flightsim_opencv INTERFACE ${OPENCV_${mod}_LIBRARY})
endforeach()
add_library(OpenCV::minimal ALIAS flightsim_opencv)
