// SPDX-License-Identifier: MIT
// viewer_svc's command-line flags and the scenario's `viewer:` section onto ViewerConfig.
// Each flag's help names its default.
#pragma once

#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "scenario/scenario.hpp"
#include "viewer_svc/render/egl_context.hpp"
#include "viewer_svc/src/viewer_config.hpp"

namespace flightsim::viewer {

struct ViewerOptionText {
  std::vector<std::string> iso;       // quantity=value[,colour_by[,min,max[,opacity]]]
  std::string camera = default_settings().camera;
  std::string plane = default_settings().plane.normal;
  std::string plane_range;            // min,max
  std::string egl = "auto";
};

void add_viewer_options(CLI::App& app, ViewerConfig& config, ViewerOptionText& text);

// Applies the text options; throws CLI::ValidationError naming the bad one.
void finish_viewer_options(const ViewerOptionText& text, ViewerConfig& config, EglPlatform& platform);

// The scenario's `viewer:` section, for every setting whose flag was not given (flags win).
void apply_scenario_viewer(const scenario::ViewerSettings& v, const CLI::App& app, ViewerConfig& config);

}  // namespace flightsim::viewer
