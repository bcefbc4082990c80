// SPDX-License-Identifier: MIT
#pragma once
// Exchange over MPI: non-blocking point-to-point halo messages (MPI_Irecv into the halo rows,
// MPI_Isend from packed buffers), MPI_Allreduce for sums. Buffers are sized once, at
// construction, for the largest row the solver exchanges.
#include "mesh/partition.hpp"
#include "parallel/exchange.hpp"

#include <mpi.h>

#include <vector>

namespace flightsim::solver {

class MpiExchange final : public Exchange {
 public:
  MpiExchange(MPI_Comm comm, HaloPlan plan, std::size_t max_row_bytes = 256);
  ~MpiExchange() override;
  MpiExchange(const MpiExchange&) = delete;
  MpiExchange& operator=(const MpiExchange&) = delete;

  using Exchange::start;
  void start(std::byte* rows, std::size_t row_bytes) override;
  void finish() override;
  void sum(std::span<double> values) override;
  void min(std::span<double> values) override;
  bool any(bool flag) override;
  [[nodiscard]] int rank() const noexcept override { return rank_; }
  [[nodiscard]] int size() const noexcept override { return size_; }
  [[nodiscard]] const HaloPlan& plan() const noexcept { return plan_; }
  [[nodiscard]] MPI_Comm comm() const noexcept { return comm_; }

 private:
  MPI_Comm comm_;
  HaloPlan plan_;
  int rank_ = 0, size_ = 1;
  std::size_t max_row_bytes_;
  std::vector<std::vector<std::byte>> send_buffers_;
  std::vector<MPI_Request> requests_;
  std::vector<double> reduce_buffer_;
  bool in_flight_ = false;
};

}  // namespace flightsim::solver
