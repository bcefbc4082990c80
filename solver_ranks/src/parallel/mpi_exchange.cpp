// SPDX-License-Identifier: MIT
#include "parallel/mpi_exchange.hpp"

#include <algorithm>
#include <cstring>
#include <stdexcept>

namespace flightsim::solver {

namespace {
constexpr int halo_tag = 7301;
}

MpiExchange::MpiExchange(MPI_Comm comm, HaloPlan plan, std::size_t max_row_bytes)
    : comm_(comm), plan_(std::move(plan)), max_row_bytes_(max_row_bytes) {
  MPI_Comm_rank(comm_, &rank_);
  MPI_Comm_size(comm_, &size_);
  for (const HaloNeighbour& nb : plan_.neighbours) send_buffers_.emplace_back(nb.send.size() * max_row_bytes_);
  requests_.resize(2 * plan_.neighbours.size(), MPI_REQUEST_NULL);
  reduce_buffer_.reserve(64);  // sum() of up to 64 values without allocating
}

MpiExchange::~MpiExchange() {
  if (in_flight_) MPI_Waitall(static_cast<int>(requests_.size()), requests_.data(), MPI_STATUSES_IGNORE);
}

void MpiExchange::start(std::byte* rows, std::size_t row_bytes) {
  if (row_bytes > max_row_bytes_) throw std::logic_error("MpiExchange: row larger than the buffers");
  if (in_flight_) throw std::logic_error("MpiExchange: start() while an exchange is in flight");
  const std::size_t nn = plan_.neighbours.size();
  for (std::size_t k = 0; k < nn; ++k) {
    const HaloNeighbour& nb = plan_.neighbours[k];
    MPI_Irecv(rows + nb.recv_begin * row_bytes, static_cast<int>(nb.recv_count * row_bytes), MPI_BYTE, nb.rank,
              halo_tag, comm_, &requests_[k]);
  }
  for (std::size_t k = 0; k < nn; ++k) {
    const HaloNeighbour& nb = plan_.neighbours[k];
    std::byte* buf = send_buffers_[k].data();
    for (std::size_t i = 0; i < nb.send.size(); ++i) std::memcpy(buf + i * row_bytes, rows + nb.send[i] * row_bytes, row_bytes);
    MPI_Isend(buf, static_cast<int>(nb.send.size() * row_bytes), MPI_BYTE, nb.rank, halo_tag, comm_,
              &requests_[nn + k]);
  }
  in_flight_ = true;
}

void MpiExchange::finish() {
  if (!in_flight_) return;
  MPI_Waitall(static_cast<int>(requests_.size()), requests_.data(), MPI_STATUSES_IGNORE);
  in_flight_ = false;
}

void MpiExchange::sum(std::span<double> values) {
  // One collective; for a given rank count MPI's reduction order is fixed, so the result is
  // reproducible run to run and the same on every rank.
  reduce_buffer_.assign(values.begin(), values.end());
  MPI_Allreduce(reduce_buffer_.data(), values.data(), static_cast<int>(values.size()), MPI_DOUBLE, MPI_SUM, comm_);
}

void MpiExchange::min(std::span<double> values) {
  reduce_buffer_.assign(values.begin(), values.end());
  MPI_Allreduce(reduce_buffer_.data(), values.data(), static_cast<int>(values.size()), MPI_DOUBLE, MPI_MIN, comm_);
}

bool MpiExchange::any(bool flag) {
  int in = flag ? 1 : 0, out = 0;
  MPI_Allreduce(&in, &out, 1, MPI_INT, MPI_MAX, comm_);
  return out != 0;
}

}  // namespace flightsim::solver
