// SPDX-License-Identifier: MIT
#pragma once
// A service that rejoins a running run (DESIGN §2, issue 22) publishes its last message again:
// the same bytes from a new writer. The recording keeps one copy. Only the lock-step topics'
// small samples are compared (a rejoining dynamics_svc or control_svc sends state, rotor_cmd and
// events, never field slices), and only over a window of recent steps, so memory stays bounded.
#include <cstdint>
#include <map>
#include <set>
#include <span>
#include <utility>

#include "bus/cdr_step.hpp"
#include "util/checkpoint_file.hpp"

namespace flightsim::recorder {

class RepeatFilter {
 public:
  static constexpr std::size_t largest_compared = 64 * 1024;  // bytes
  static constexpr std::int64_t window_steps = 1024;

  // False when this channel already had a sample of the same step with these bytes.
  bool first_time(std::uint16_t channel, std::span<const std::uint8_t> cdr) {
    if (cdr.size() > largest_compared) return true;
    const std::int64_t step = bus::step_of(cdr);
    if (step < newest_ - window_steps) return true;  // older than anything a rejoin sends again
    const std::uint64_t hash = util::fnv1a64({reinterpret_cast<const char*>(cdr.data()), cdr.size()});
    if (!seen_[step].emplace(channel, hash).second) {
      ++repeats_;
      return false;
    }
    if (step > newest_) {
      newest_ = step;
      seen_.erase(seen_.begin(), seen_.lower_bound(newest_ - window_steps));
    }
    return true;
  }
  [[nodiscard]] std::uint64_t repeats() const noexcept { return repeats_; }

 private:
  std::int64_t newest_ = 0;
  std::map<std::int64_t, std::set<std::pair<std::uint16_t, std::uint64_t>>> seen_;
  std::uint64_t repeats_ = 0;
};

}  // namespace flightsim::recorder
