// SPDX-License-Identifier: MIT
#include "meshgen/gmsh_scope.hpp"

#include <gmsh.h>

namespace flightsim::meshgen {

GmshScope::GmshScope(int threads, bool verbose) {
  gmsh::initialize(0, nullptr, false);
  gmsh::option::setNumber("General.Terminal", verbose ? 1 : 0);
  gmsh::option::setNumber("General.Verbosity", verbose ? 4 : 1);
  gmsh::option::setNumber("General.NumThreads", threads > 0 ? threads : 1);
}

GmshScope::~GmshScope() { gmsh::finalize(); }

}  // namespace flightsim::meshgen
