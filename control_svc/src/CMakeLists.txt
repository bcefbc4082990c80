# SPDX-License-Identifier: MIT
# Domain code of control_svc: mixing, the octorotor and tiltrotor laws, the mission phase
# machine and the flight controller that composes them. No DDS.
add_library(flightsim_control STATIC
  flight_angles.cpp
  flight_controller.cpp
  mission.cpp
  mixing.cpp
  octorotor_pd_law.cpp
  open_loop_law.cpp
  tiltrotor_law.cpp)
add_library(flightsim::control ALIAS flightsim_control)
target_include_directories(flightsim_control PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(flightsim_control PUBLIC flightsim::scenario flightsim::frames flightsim::util Eigen3::Eigen
                      PRIVATE flightsim::warnings)
