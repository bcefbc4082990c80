// SPDX-License-Identifier: MIT
#pragma once
// A process's own state in a checkpoint (checkpoint_file.hpp): plain doubles, written in a fixed
// order by a save_state and read back in that order by its restore_state. Whole numbers and
// flags are stored as doubles (exact below 2^53).
#include "geometry/vec3.hpp"
#include "util/checkpoint_file.hpp"

#include <span>
#include <string>
#include <vector>

namespace flightsim::util {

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
      throw CheckpointError("the checkpoint's state is shorter than this process's (" + std::to_string(in.size()) +
                            " values): another model, law or aircraft?");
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

}  // namespace flightsim::util
