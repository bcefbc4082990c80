// SPDX-License-Identifier: MIT
#pragma once
// The sliding-interface tests' case: two bladeless rotor zones, one with its axis tilted 30
// degrees, meshed apart from the body zone by meshgen (sliding layout) in a sphere of radius
// 4 m (about 7 500 cells, 1 s). Solver units are the file's metres.
#include "assembly/sliding_interface.hpp"
#include "mesh/raw_mesh.hpp"
#include "motion/rigid_pose.hpp"

#include <filesystem>
#include <vector>

namespace flightsim::solver::testing {

void write_two_zone_mesh(const std::filesystem::path& file);
// The two-zone mesh as read back (meshed into a temporary file, once per process).
const RawMesh& two_zone_raw_mesh();
// The same geometry in one conformal mesh (the zones share their surfaces' nodes), the
// reference without sliding interfaces; `size` scales the interface size and the growth.
void write_two_zone_conformal_mesh(const std::filesystem::path& file, double size = 1.0);
void write_two_zone_mesh(const std::filesystem::path& file, double size);
std::vector<InterfaceAxis> two_zone_axes();
// Zone poses at time t: the body at rest, each rotor zone turned by omega t about its axis.
std::vector<RigidPose> two_zone_poses(const Mesh& mesh, double t, double omega);

}  // namespace flightsim::solver::testing
