# SPDX-License-Identifier: MIT
# Pure domain code: 6-DOF rigid body, wrench sums (Euler angles are common/frames). No DDS, clock or threads.
add_library(flightsim_dynamics STATIC
  rigid_body_6dof.cpp
  rotation_step.cpp
  wrench_sum.cpp)
add_library(flightsim::dynamics ALIAS flightsim_dynamics)
# Both `#include "rigid_body_6dof.hpp"` and `#include "dynamics_svc/src/rigid_body_6dof.hpp"` work.
target_include_directories(flightsim_dynamics PUBLIC
  "${CMAKE_CURRENT_SOURCE_DIR}" "${PROJECT_SOURCE_DIR}")
target_link_libraries(flightsim_dynamics PUBLIC flightsim::frames Eigen3::Eigen PRIVATE flightsim::warnings)
