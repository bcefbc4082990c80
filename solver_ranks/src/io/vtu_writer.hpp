// SPDX-License-Identifier: MIT
#pragma once
// ParaView output: one VTU piece per rank (owned cells, binary appended data, UInt64 headers),
// a PVTU written by rank 0 naming every rank's piece, and a PVD time series of the PVTUs.
// Cell data: density, velocity, pressure, Mach, Q-criterion (SI units), rank, zone.
#include "mesh/mesh.hpp"
#include "motion/grid_geometry.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace flightsim::solver {

struct CellOutput {  // owned cells, SI
  std::vector<double> density, velocity /* 3 per cell */, pressure, mach, q_criterion;
  int rank = 0;
};

// Points are the mesh nodes at the geometry's current pose, scaled by length_m.
void write_vtu_piece(const std::filesystem::path& file, const Mesh& mesh, const GridGeometry& geo, double length_m,
                     const CellOutput& out);
void write_pvtu(const std::filesystem::path& file, const std::vector<std::string>& pieces);

// dir/<stem>.pvd listing every PVTU written so far (rewritten on each add).
class PvdSeries {
 public:
  explicit PvdSeries(std::filesystem::path file) : file_(std::move(file)) {}
  void add(double time_s, const std::string& relative_file);

 private:
  std::filesystem::path file_;
  std::vector<std::pair<double, std::string>> entries_;
};

}  // namespace flightsim::solver
