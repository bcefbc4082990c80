// SPDX-License-Identifier: MIT
#pragma once
// A test mesh written by rank 0 and read by every rank (the path is broadcast); a folder that
// all ranks share.
#include "mesh/gmsh_reader.hpp"
#include "support/test_meshes.hpp"

#include <mpi.h>
#include <unistd.h>

#include <filesystem>
#include <functional>
#include <memory>
#include <string>

namespace flightsim::solver::testing {

inline int world_rank() {
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  return rank;
}

inline Mesh shared_test_mesh(const std::string& stem, const std::function<void(const std::filesystem::path&)>& write) {
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  std::unique_ptr<TempMesh> file;
  std::string path;
  if (rank == 0) {
    file = std::make_unique<TempMesh>(stem);
    write(file->path());
    path = file->path().string();
  }
  int len = static_cast<int>(path.size());
  MPI_Bcast(&len, 1, MPI_INT, 0, MPI_COMM_WORLD);
  path.resize(static_cast<std::size_t>(len));
  MPI_Bcast(path.data(), len, MPI_CHAR, 0, MPI_COMM_WORLD);
  Mesh m = load_gmsh_mesh(path);
  MPI_Barrier(MPI_COMM_WORLD);  // every rank has read it before rank 0 removes it
  return m;
}

// A folder name shared by all ranks (rank 0's pid, broadcast), removed at the end.
struct SharedDir {
  std::filesystem::path path;
  explicit SharedDir(const std::string& stem) {
    long id = world_rank() == 0 ? static_cast<long>(::getpid()) : 0;
    MPI_Bcast(&id, 1, MPI_LONG, 0, MPI_COMM_WORLD);
    path = std::filesystem::temp_directory_path() / (stem + "_" + std::to_string(id));
  }
  SharedDir(const SharedDir&) = delete;
  SharedDir& operator=(const SharedDir&) = delete;
  ~SharedDir() {
    MPI_Barrier(MPI_COMM_WORLD);
    std::error_code ec;
    if (world_rank() == 0) std::filesystem::remove_all(path, ec);
  }
};

}  // namespace flightsim::solver::testing
