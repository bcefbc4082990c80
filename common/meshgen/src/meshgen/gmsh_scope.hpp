// SPDX-License-Identifier: MIT
#pragma once
// Gmsh has one global state per process: this owns it for a scope (initialise, quiet, finalise).
// Not re-entrant; the solver's GmshSession must not be alive at the same time.
namespace flightsim::meshgen {

class GmshScope {
 public:
  explicit GmshScope(int threads = 1, bool verbose = false);
  ~GmshScope();
  GmshScope(const GmshScope&) = delete;
  GmshScope& operator=(const GmshScope&) = delete;
};

}  // namespace flightsim::meshgen
