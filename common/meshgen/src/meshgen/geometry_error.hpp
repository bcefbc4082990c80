// SPDX-License-Identifier: MIT
#pragma once
#include <stdexcept>

namespace flightsim::meshgen {

// Invalid geometry parameters, a failed CAD operation or a mesh that breaks the naming contract;
// what() says which parameter or entity and why.
class GeometryError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace flightsim::meshgen
