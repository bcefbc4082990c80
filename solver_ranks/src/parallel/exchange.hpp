// SPDX-License-Identifier: MIT
#pragma once
// What the time-stepping driver needs from the ranks: halo exchange of per-cell rows (started,
// then finished after interior work, so messages travel while faces are computed) and global
// reductions. FlowSolver without an Exchange runs serially and calls no MPI.
#include <cstddef>
#include <span>
#include <type_traits>

namespace flightsim::solver {

class Exchange {
 public:
  virtual ~Exchange() = default;

  // Sends the owned rows of `rows` (row_bytes each) that neighbours hold as halo, and receives
  // this rank's halo rows into `rows`; the buffer must stay untouched until finish().
  virtual void start(std::byte* rows, std::size_t row_bytes) = 0;
  virtual void finish() = 0;
  // In place: element-wise sum over all ranks (deterministic: the same on every rank).
  virtual void sum(std::span<double> values) = 0;
  // In place: element-wise minimum over all ranks.
  virtual void min(std::span<double> values) = 0;
  // True on every rank if `flag` is true on any rank.
  virtual bool any(bool flag) = 0;
  [[nodiscard]] virtual int rank() const noexcept = 0;
  [[nodiscard]] virtual int size() const noexcept = 0;

  template <class T>
  void start(std::span<T> rows) {
    static_assert(std::is_trivially_copyable_v<T>);
    start(reinterpret_cast<std::byte*>(rows.data()), sizeof(T));
  }
};

}  // namespace flightsim::solver
