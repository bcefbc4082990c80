// SPDX-License-Identifier: MIT
#pragma once
// A flight model's own state in a checkpoint (io/checkpoint.hpp keeps it beside the flow): plain
// doubles, written in a fixed order by save_state and read back in that order by restore_state.
// Whole numbers and flags are stored as doubles (exact below 2^53).
#include "geometry/vec3.hpp"
#include "io/checkpoint.hpp"

#include <span>
#include <string>
#include <vector>

namespace flightsim::solver {

struct StateWriter {
  std::vector<double>& out;
  void put(double v) { out.push_back(v); }
  void put(std::span<const double> v) { out.insert(out.end(), v.begin(), v.end()); }
  void put(const Vec3& v) { out.insert(out.end(), {v.x, v.y, v.z}); }
};

// Throws CheckpointError when the state runs short (a checkpoint of another model or aircraft).
struct StateReader {
  std::span<const double> in;
  std::size_t at = 0;
  double next() {
    if (at >= in.size())
      throw CheckpointError("the checkpoint's rotor-model state is shorter than this model's (" +
                            std::to_string(in.size()) + " values): another rotor model or aircraft?");
    return in[at++];
  }
  void take(std::span<double> v) {
    for (double& x : v) x = next();
  }
  Vec3 vec3() {
    const double x = next(), y = next();
    return {x, y, next()};
  }
  [[nodiscard]] bool done() const noexcept { return at == in.size(); }
};

}  // namespace flightsim::solver
