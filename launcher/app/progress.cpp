// SPDX-License-Identifier: MIT
#include "progress.hpp"

#include <cstdio>

namespace flightsim::launcher {

std::string progress_line(const Progress& p) {
  const double fraction = p.steps > 0 ? static_cast<double>(p.step) / static_cast<double>(p.steps) : 0.0;
  char eta[32] = "--:--";
  if (p.steps_per_s > 0.0) {
    const auto left = static_cast<long long>((p.steps - p.step) / p.steps_per_s + 0.5);
    std::snprintf(eta, sizeof eta, "%lld:%02lld", left / 60, left % 60);
  }
  char rate[32];
  std::snprintf(rate, sizeof rate, p.steps_per_s >= 10.0 || p.steps_per_s == 0.0 ? "%.0f" : "%.2g", p.steps_per_s);
  char text[160];
  std::snprintf(text, sizeof text, "step %lld/%lld (%3.0f%%)  t = %.3f s  %s steps/s  ETA %s",
                static_cast<long long>(p.step), static_cast<long long>(p.steps), 100.0 * fraction,
                static_cast<double>(p.step) * p.dt_s, rate, eta);
  std::string line = p.detail.empty() ? std::string(text) : text + ("  " + p.detail);
  return p.note.empty() ? line : line + "  [" + p.note + "]";
}

}  // namespace flightsim::launcher
