// SPDX-License-Identifier: MIT
// A layering test's input (not built).
#pragma once
#include "mesh/cell_shapes.hpp"
